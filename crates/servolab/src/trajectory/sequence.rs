//! Pieces one after another, with holds (dwells) between them.

use super::{hold, Trajectory, TrajectoryError};

/// Trajectories in sequence: piece k runs on [start_k, start_k + duration_k] in its own
/// time t − start_k; before the first start the sequence holds the first piece's start,
/// between pieces it holds the previous piece's end (a dwell), and after the last it holds
/// the last piece's end.
#[derive(Clone, Debug, PartialEq)]
pub struct Sequence {
    starts: Vec<f64>,
    pieces: Vec<Trajectory>,
}

impl Sequence {
    /// A sequence with its first piece starting at `start` [s] (finite, ≥ 0).
    pub fn new(start: f64, first: Trajectory) -> Result<Self, TrajectoryError> {
        if !(start.is_finite() && start >= 0.0) {
            return Err(TrajectoryError(format!("start: expected a finite number ≥ 0, found {start}")));
        }
        Ok(Self { starts: vec![start], pieces: vec![first] })
    }

    /// Appends `piece` to start `dwell` seconds (finite, ≥ 0) after the previous piece ends.
    /// Errors: another joint count, or a start that is not the previous end (|Δq| > 1e-12
    /// per joint: the reference would jump), or a bad dwell.
    pub fn push(&mut self, dwell: f64, piece: Trajectory) -> Result<(), TrajectoryError> {
        let k = self.pieces.len();
        if !(dwell.is_finite() && dwell >= 0.0) {
            return Err(TrajectoryError(format!("dwell: expected a finite number ≥ 0, found {dwell}")));
        }
        if piece.dof() != self.dof() {
            return Err(TrajectoryError(format!(
                "pieces[{k}]: expected {} joints (as pieces[0]), found {}",
                self.dof(),
                piece.dof()
            )));
        }
        let end = self.end();
        if let Some(i) = piece.start().iter().zip(end).position(|(a, b)| (a - b).abs() > 1e-12) {
            return Err(TrajectoryError(format!(
                "pieces[{k}]: starts at q[{i}] = {}, expected the previous end {} (|Δq| ≤ 1e-12: the reference \
                 would jump)",
                piece.start()[i],
                end[i]
            )));
        }
        let start = self.duration() + dwell;
        if !start.is_finite() {
            return Err(TrajectoryError(format!("dwell: pieces[{k}] would start at {start} s")));
        }
        self.starts.push(start);
        self.pieces.push(piece);
        Ok(())
    }

    /// Number of joints.
    pub fn dof(&self) -> usize {
        self.pieces[0].dof()
    }

    /// When the last piece ends [s].
    pub fn duration(&self) -> f64 {
        let k = self.pieces.len() - 1;
        self.starts[k] + self.pieces[k].duration()
    }

    /// The first piece's start.
    pub fn start(&self) -> &[f64] {
        self.pieces[0].start()
    }

    /// The last piece's end.
    pub fn end(&self) -> &[f64] {
        self.pieces[self.pieces.len() - 1].end()
    }

    /// Each piece's start time [s].
    pub fn starts(&self) -> &[f64] {
        &self.starts
    }

    /// The pieces.
    pub fn pieces(&self) -> &[Trajectory] {
        &self.pieces
    }

    /// q, q̇, q̈ at time `t` (allocation-free; a binary search for the piece).
    #[inline]
    pub fn sample(&self, t: f64, q: &mut [f64], qd: &mut [f64], qdd: &mut [f64]) {
        // the last piece started by t (piece 0, at a negative local time, before the first start)
        let k = self.starts.partition_point(|&s| s <= t).saturating_sub(1);
        let (start, piece) = (self.starts[k], &self.pieces[k]);
        if t >= start + piece.duration() {
            // the hold after piece k, exact even where t − start rounds below its duration
            hold(piece.end(), q, qd, qdd);
        } else {
            piece.sample(t - start, q, qd, qdd);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::{PointToPoint, Profile};
    use super::*;

    fn cubic(q0: f64, q1: f64, t: f64) -> Trajectory {
        PointToPoint::new(Profile::Cubic, &[q0], &[q1], t).unwrap().into()
    }

    #[test]
    fn dwell_holds_the_previous_end() {
        let mut s = Sequence::new(0.5, cubic(0.0, 1.0, 1.0)).unwrap();
        s.push(0.25, cubic(1.0, -1.0, 2.0)).unwrap();
        assert_eq!((s.starts(), s.duration(), s.end()), (&[0.5, 1.75][..], 3.75, &[-1.0][..]));
        let (mut q, mut qd, mut qdd) = ([0.0], [0.0], [0.0]);
        for (t, want) in [(0.0, 0.0), (1.5, 1.0), (1.6, 1.0), (1.75, 1.0), (2.75, 0.0), (3.75, -1.0), (9.0, -1.0)] {
            s.sample(t, &mut q, &mut qd, &mut qdd);
            assert!((q[0] - want).abs() < 1e-15, "t = {t}: q = {}", q[0]);
        }
    }

    #[test]
    fn rejects_a_jump_a_bad_dwell_and_another_joint_count() {
        let mut s = Sequence::new(0.0, cubic(0.0, 1.0, 1.0)).unwrap();
        assert!(s.push(0.0, cubic(1.5, 2.0, 1.0)).unwrap_err().0.starts_with("pieces[1]: starts at q[0] = 1.5"));
        assert!(s.push(-1.0, cubic(1.0, 2.0, 1.0)).unwrap_err().0.starts_with("dwell: "));
        let two = PointToPoint::new(Profile::Cubic, &[1.0; 2], &[0.0; 2], 1.0).unwrap();
        assert!(s.push(0.0, two.into()).unwrap_err().0.starts_with("pieces[1]: expected 1 joints"));
        assert!(Sequence::new(f64::NAN, cubic(0.0, 1.0, 1.0)).unwrap_err().0.starts_with("start: "));
        assert_eq!(s.pieces().len(), 1);
    }
}

// The joint-design panel: the form → POST /api/tune on every input (debounced 30 ms) → the
// gains, poles, Routh column, e_ss, J_eff range and the predicted steps; the Run button →
// POST /api/run of a scenario written from the design (designScenario below) → the simulated
// nonlinear response beside the prediction.
import { $, api, debounce, el, fmt, fmt4, table } from './api.js';
import { Plot } from './plots.js';

/** What the page knows of a model: GET /api/model's object, cached per source + drives. */
const models = new Map();
export async function modelInfo(source, drives) {
  const key = `${source}\n${drives ?? ''}`;
  if (!models.has(key)) {
    const q = new URLSearchParams({ source });
    if (drives) q.set('drives', drives);
    models.set(key, api(`/api/model?${q}`).catch((e) => { models.delete(key); throw e; }));
  }
  return models.get(key);
}

/** The start configuration the lab uses: 0 for every joint, moved into its limits (the scenario default). */
export function homeQ(model) {
  return model.joints.map((j) => {
    const lo = j.limits?.lower ?? -Infinity;
    const hi = j.limits?.upper ?? Infinity;
    return Math.min(Math.max(0, lo), hi);
  });
}

const num = (id) => {
  const v = $(id).value.trim();
  return v === '' ? undefined : Number(v);
};
const toml = (x) => (typeof x === 'string' ? JSON.stringify(x) : Array.isArray(x) ? `[${x.map(toml).join(', ')}]` : String(x));

export class DesignPanel {
  constructor(lab) {
    this.lab = lab;
    this.seq = 0;
    this.last = null; // the last /api/tune reply
    this.abort = null;
    this.stepPlot = new Plot($('step-plot'), {
      xLabel: 't [s]', yLabel: 'θ / step',
      series: [{ label: 'PD' }, { label: 'PID' }, { label: 'reference', stroke: '#888', dash: [4, 4], width: 1 }],
    });
    this.polePlot = new Plot($('pole-plot'), {
      xLabel: 'Re s [1/s]', yLabel: 'Im s [1/s]', scatter: true,
      series: [{ label: 'PD poles', stroke: '#1f6feb' }, { label: 'PID poles', stroke: '#d1242f' }],
    });
    this.runPlot = new Plot($('run-plot'), {
      xLabel: 't [s]', yLabel: 'q [rad]',
      series: [{ label: 'simulated q' }, { label: 'reference', stroke: '#888', dash: [4, 4], width: 1 }, { label: 'predicted (linear)', stroke: '#1a7f37', dash: [2, 3] }],
    });
    this.voltPlot = new Plot($('volt-plot'), {
      xLabel: 't [s]', yLabel: 'V [V]', height: 150,
      series: [{ label: 'voltage', stroke: '#9a6700' }, { label: '+V_max', stroke: '#d1242f', dash: [6, 4], width: 1 }, { label: '−V_max', stroke: '#d1242f', dash: [6, 4], width: 1 }],
    });

    const update = debounce(() => this.update(), 30);
    // a slider and its number field move together
    for (const id of ['omega', 'zeta', 'ki-margin']) {
      const s = $(id);
      const n = $(`${id}-num`);
      s.addEventListener('input', () => { n.value = s.value; update(); });
      s.addEventListener('change', () => { n.value = s.value; update(); });
      n.addEventListener('input', () => { if (n.value !== '') s.value = n.value; update(); });
    }
    for (const id of ['inertia', 'damping', 'gain', 'step', 'vmax', 'kp-in', 'kd-in', 'ki-in', 'drives', 'inertia-at', 'joint']) {
      $(id).addEventListener('input', update);
      $(id).addEventListener('change', update);
    }
    for (const r of document.querySelectorAll('input[name=mode]')) r.addEventListener('change', () => { this.showMode(); update(); });
    $('source').addEventListener('change', () => this.sourceChanged());
    $('run').addEventListener('click', () => this.run());
  }

  mode() {
    return document.querySelector('input[name=mode]:checked').value;
  }

  showMode() {
    $('design-fields').hidden = this.mode() !== 'design';
    $('given-fields').hidden = this.mode() !== 'given';
  }

  async sourceChanged() {
    const src = $('source').value;
    $('plant-fields').hidden = src !== 'plant';
    $('model-fields').hidden = src === 'plant';
    if (src !== 'plant') {
      try {
        const m = await modelInfo(src, $('drives').value.trim() || undefined);
        const sel = $('joint');
        const keep = sel.value;
        sel.replaceChildren(...m.joints.map((j) => el('option', { value: String(j.number) }, `${j.number}: ${j.name}`)));
        if (keep && m.joints.some((j) => String(j.number) === keep)) sel.value = keep;
        else if (m.joints.length > 1) sel.value = '2';
      } catch (e) {
        $('design-error').textContent = e.message;
        return;
      }
    }
    this.update();
  }

  /** The TuneQuery of the form (names as the API's /api/tune and Python's servolab.tune). */
  query() {
    const src = $('source').value;
    const q = {};
    if (src === 'plant') {
      q.inertia = num('inertia');
      q.damping = num('damping');
      q.gain = num('gain');
    } else {
      q.model = src;
      q.joint = $('joint').value;
      const d = $('drives').value.trim();
      if (d) q.drives = d;
      q.inertia_at = $('inertia-at').value;
    }
    const step = num('step');
    if (step !== undefined) q.step = step;
    const vmax = num('vmax');
    if (vmax !== undefined) q.vmax = vmax;
    if (this.mode() === 'design') {
      q.omega = num('omega-num');
      q.zeta = num('zeta-num');
      q.ki_margin = num('ki-margin-num');
    } else {
      q.kp = num('kp-in');
      q.kd = num('kd-in');
      const ki = num('ki-in');
      if (ki !== undefined) q.ki = ki;
    }
    for (const k of Object.keys(q)) if (q[k] === undefined || Number.isNaN(q[k])) delete q[k];
    return q;
  }

  async update() {
    const seq = ++this.seq;
    this.abort?.abort();
    this.abort = new AbortController();
    const q = this.query();
    let d;
    try {
      d = await api('/api/tune', q, { signal: this.abort.signal });
    } catch (e) {
      if (e.name === 'AbortError') return;
      if (seq === this.seq) {
        $('design-error').textContent = e.message;
        document.body.dataset.designSeq = String(seq);
      }
      return;
    }
    if (seq !== this.seq) return;
    this.last = { query: q, reply: d };
    $('design-error').textContent = '';
    this.render(d);
    document.body.dataset.designSeq = String(seq); // tests wait on this
  }

  render(d) {
    $('kp').textContent = fmt(d.kp);
    $('kd').textContent = fmt(d.kd);
    $('ki').textContent = fmt(d.pid?.ki);
    $('ki-max').textContent = fmt(d.ki_max);
    const jointEss = d.joint?.ess_joint_per_unit_disturbance;
    $('ess').textContent = jointEss !== undefined
      ? `${fmt4(jointEss)} rad per N·m at the joint`
      : `${fmt4(d.ess_per_unit_disturbance)} rad per N·m`;
    $('kp-unit').textContent = d.joint ? `(joint ${d.joint.number} ${d.joint.name}, J_eff = ${fmt4(d.joint.j_eff)} kg·m²)` : '';
    $('server-ms').textContent = d.server_ms === undefined ? '–' : fmt4(d.server_ms);
    $('warnings').replaceChildren(...(d.warnings ?? []).map((w) => el('div', {}, `⚠ ${w.message}`)));

    // poles: one x per pole, sorted by real part (uPlot wants x ascending)
    const pts = [...(d.poles ?? []).map((p) => [p[0], p[1], null]), ...(d.pid?.poles ?? []).map((p) => [p[0], null, p[1]])];
    pts.push([0, null, null]); // keep the imaginary axis in view
    pts.sort((a, b) => a[0] - b[0]);
    this.polePlot.set(pts.map((p) => p[0]), [pts.map((p) => p[1]), pts.map((p) => p[2])]);

    // Routh table's first column of the PID loop, s^n … s^0
    const col = d.pid?.routh_first_column ?? [];
    $('routh').replaceChildren(
      table(['row', 'first column'], col.map((v, i) => [`s^${col.length - 1 - i}`, fmt4(v)])),
      el('div', { class: 'small' }, `${d.pid?.routh_sign_changes ?? '?'} sign changes: PID loop ${d.pid?.stable ? 'stable' : 'UNSTABLE'}; K_i < ${fmt4(d.ki_max)} keeps it stable`),
    );

    $('jeff').replaceChildren(d.inertia_range
      ? table(['J_eff', 'kg·m²', 'PD smallest ζ', 'PD stable', 'PID smallest ζ', 'PID stable'],
        d.inertia_range.map((r) => [r.at, fmt4(r.j_eff), fmt4(r.pd.zeta_min), r.pd.stable ? 'yes' : 'no', fmt4(r.pid.zeta_min), r.pid.stable ? 'yes' : 'no']))
      : el('div', { class: 'small' }, 'a bare plant: J is fixed'));

    const c = d.curves;
    if (c) this.stepPlot.set(c.time, [c.pd, c.pid, c.time.map(() => 1)]);
    const m = (s) => (s ? `rise ${fmt4(s.rise_time)} s, settling ${fmt4(s.settling_time)} s, overshoot ${fmt4(s.overshoot)} %` : '–');
    $('step-metrics').textContent = `PD: ${m(d.step)} · PID: ${m(d.pid?.step)}`;
  }

  /**
   * The scenario the Run button simulates, as TOML text (the schema: servolab::scenario):
   *
   *   name = "lab-design"
   *   model = "SOURCE"                 # a model joint; or a [plant] table (J, B, K, V_max) for a bare plant
   *   [drives]                         # only with a drives file and/or V_max
   *   file = "DRIVES"                  # the drives file
   *   [drives.N]                       # V_max on the designed joint
   *   voltage_limit = VMAX
   *   [simulation]                     # RK4 at 0.1 ms, control at 1 kHz, for the duration field
   *   duration = T
   *   dt = 1e-4
   *   integrator = "rk4"
   *   control_rate = 1000.0
   *   [initial]
   *   q = Q0                           # 0 per joint moved into its limits (homeQ)
   *   [controller]
   *   type = "pid" | "pd"
   *   derivative = "measurement"
   *   kp = [...]                       # the design's gains on joint N; the other joints hold
   *   kd = [...]                       # still under PD/PID tuned at ω = 40 rad/s, ζ = 1
   *   ki = [...]                       # (pid only)
   *   [reference]
   *   type = "step"
   *   target = Q0 + step on joint N
   */
  async designScenario(type) {
    const { query: q, reply: d } = this.last;
    const pid = type === 'pid';
    const lines = ['name = "lab-design"'];
    const gains = pid ? { kp: d.pid.kp, kd: d.pid.kd, ki: d.pid.ki } : { kp: d.kp, kd: d.kd };
    const step = q.step ?? d.step_size;
    const sim = ['[simulation]', `duration = ${Number($('run-duration').value) || 1}`, 'dt = 1e-4', 'integrator = "rk4"', 'control_rate = 1000.0'];
    if (!q.model) {
      lines.push('[plant]', `inertia = ${q.inertia}`, `damping = ${q.damping}`, `gain = ${q.gain}`);
      if (q.vmax !== undefined) lines.push(`voltage_limit = ${q.vmax}`);
      lines.push(...sim, '[controller]', `type = "${type}"`, 'derivative = "measurement"');
      for (const [k, v] of Object.entries(gains)) lines.push(`${k} = ${v}`);
      lines.push('[reference]', 'type = "step"', `target = ${step}`);
      return { toml: lines.join('\n') + '\n', joint: 'plant', q0: 0, step, vmax: q.vmax ?? d.plant?.voltage_limit };
    }
    const m = await modelInfo(q.model, q.drives);
    const k = Number(q.joint) - 1;
    const q0 = homeQ(m);
    const g = { kp: [], kd: [], ki: [] };
    for (let j = 0; j < m.joints.length; j++) {
      let gj = gains;
      if (j !== k) {
        const o = await this.holdGains(q.model, q.drives, j + 1);
        gj = pid ? { kp: o.pid.kp, kd: o.pid.kd, ki: o.pid.ki } : { kp: o.kp, kd: o.kd };
      }
      for (const key of Object.keys(gains)) g[key].push(gj[key]);
    }
    lines.push(`model = ${toml(q.model)}`);
    if (q.drives || q.vmax !== undefined) {
      lines.push('[drives]');
      if (q.drives) lines.push(`file = ${toml(q.drives)}`);
      if (q.vmax !== undefined) lines.push(`[drives.${k + 1}]`, `voltage_limit = ${q.vmax}`);
    }
    const target = q0.slice();
    target[k] += step;
    lines.push(...sim, '[initial]', `q = ${toml(q0)}`, '[controller]', `type = "${type}"`, 'derivative = "measurement"');
    for (const key of Object.keys(gains)) lines.push(`${key} = ${toml(g[key])}`);
    lines.push('[reference]', 'type = "step"', `target = ${toml(target)}`);
    const vmax = q.vmax ?? m.joints[k].drive?.voltage_limit ?? d.plant?.voltage_limit;
    return { toml: lines.join('\n') + '\n', joint: m.joints[k].name, q0: q0[k], step, vmax, model: q.model, drives: q.drives, names: m.joints.map((j) => j.name) };
  }

  /** The gains that hold joint `n` of a model during a run: the design at ω = 40 rad/s, ζ = 1 (J_eff over 100 samples), cached. */
  async holdGains(model, drives, n) {
    this.hold ??= new Map();
    const key = `${model}\n${drives ?? ''}\n${n}`;
    if (!this.hold.has(key)) {
      const body = { model, joint: String(n), omega: 40, zeta: 1, samples: 100 };
      if (drives) body.drives = drives;
      this.hold.set(key, await api('/api/tune', body));
    }
    return this.hold.get(key);
  }

  async run() {
    if (!this.last) return;
    const btn = $('run');
    btn.disabled = true;
    $('run-summary').textContent = 'running…';
    try {
      const type = $('run-controller').value;
      const sc = await this.designScenario(type);
      $('run-scenario').textContent = sc.toml;
      const r = await api('/api/run', { scenario: sc.toml, max_points: 2000 });
      const t = r.trace.time;
      const qk = r.trace[`q_${sc.joint}`];
      const ref = r.trace[`ref_${sc.joint}`] ?? t.map(() => sc.q0 + sc.step);
      // the prediction, at the trace's times: q0 + step · y(t) (y: the unit step response)
      const c = this.last.reply.curves;
      const y = c ? (type === 'pid' ? c.pid : c.pd) : null;
      const pred = y ? t.map((ti) => (ti > c.time[c.time.length - 1] ? null : sc.q0 + sc.step * interp(c.time, y, ti))) : t.map(() => null);
      this.runPlot.set(t, [qk, ref, pred]);
      const v = r.trace[`voltage_${sc.joint}`] ?? t.map(() => null);
      const vm = sc.vmax ?? null;
      this.voltPlot.set(t, [v, t.map(() => vm), t.map(() => (vm === null ? null : -vm))]);
      const j = (r.joints ?? []).find((x) => x.joint === sc.joint) ?? {};
      $('run-summary').textContent = `${r.completed ? 'completed' : `FAILED: ${r.failure}`} · ${sc.joint}: overshoot ${fmt4(j.overshoot)} %, peak |V| ${fmt4(j.peak_voltage)} V, e_ss simulated ${fmt4(j.ess_simulated)} rad (predicted ${fmt4(j.ess_predicted)}) · server ${fmt4(r.server_ms)} ms`;
      document.body.dataset.runDone = String(Number(document.body.dataset.runDone ?? 0) + 1);
      if (sc.model) this.lab.lastRun = { model: sc.model, drives: sc.drives, names: sc.names, trace: r.trace };
    } catch (e) {
      $('run-summary').textContent = '';
      $('design-error').textContent = e.message;
    } finally {
      btn.disabled = false;
    }
  }
}

/** y(x) by linear interpolation in the ascending xs. */
export function interp(xs, ys, x) {
  if (x <= xs[0]) return ys[0];
  let lo = 0;
  let hi = xs.length - 1;
  if (x >= xs[hi]) return ys[hi];
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (xs[mid] <= x) lo = mid; else hi = mid;
  }
  return ys[lo] + ((ys[hi] - ys[lo]) * (x - xs[lo])) / (xs[hi] - xs[lo]);
}

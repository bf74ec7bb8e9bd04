// The sweeps panel: POST /api/sweep streams one line per finished variant (NDJSON); the
// family plots of q, error and voltage of the joint of interest fill in as they arrive.
// Cancel aborts the fetch, and the server cancels the sweep when the connection closes.
import { $, apiStream, fmt4, table } from './api.js';
import { Plot } from './plots.js';

export class SweepPanel {
  constructor(lab) {
    this.lab = lab;
    this.abort = null;
    this.plots = {
      q: new Plot($('sweep-q'), { xLabel: 't [s]', yLabel: 'q [rad]' }),
      error: new Plot($('sweep-e'), { xLabel: 't [s]', yLabel: 'e [rad]' }),
      voltage: new Plot($('sweep-v'), { xLabel: 't [s]', yLabel: 'V [V]' }),
    };
    $('sweep-start').addEventListener('click', () => this.start());
    $('sweep-cancel').addEventListener('click', () => this.abort?.abort());
  }

  async start() {
    const key = $('sweep-key').value.trim();
    const values = $('sweep-values').value.split(',').map((s) => s.trim()).filter(Boolean).map(Number);
    const body = { scenario: $('sweep-scenario').value.trim(), grid: { [key]: values } };
    const joint = Number($('sweep-joint').value);
    if (joint > 0) body.joint = joint;
    this.abort = new AbortController();
    $('sweep-error').textContent = '';
    $('sweep-start').disabled = true;
    $('sweep-cancel').disabled = false;
    const rows = [];
    let variants = [];
    let time = null;
    const fam = { q: [], error: [], voltage: [] };
    const redraw = () => {
      const series = variants.map((v) => ({ label: v.label ?? String(v.variant) }));
      for (const [k, p] of Object.entries(this.plots)) {
        p.setSeries(series, time ?? [], variants.map((_, i) => fam[k][i] ?? (time ?? []).map(() => null)));
      }
    };
    // at most one redraw per 100 ms while lines stream in: a redraw draws every variant so
    // far, and one per line kept the page busy drawing (400 variants: the Cancel button did
    // not answer); the last state is drawn when the stream ends, however it ends
    let timer = null;
    const redrawSoon = () => { timer ??= setTimeout(() => { timer = null; redraw(); }, 100); };
    const redrawNow = () => {
      if (timer === null) return;
      clearTimeout(timer);
      timer = null;
      redraw();
    };
    try {
      await apiStream('/api/sweep', body, (m) => {
        if (m.total !== undefined) {
          variants = m.variants ?? [];
          $('sweep-progress').max = m.total;
          $('sweep-progress').value = 0;
          $('sweep-count').textContent = `0 / ${m.total}`;
        } else if (m.done !== undefined) {
          // lines of variants finished in parallel may come out of order: count them
          const n = rows.length + 1;
          $('sweep-progress').value = n;
          $('sweep-count').textContent = `${n} / ${$('sweep-progress').max}`;
          const v = m.variant ?? {};
          const i = variants.findIndex((x) => x.variant === v.variant);
          const idx = i >= 0 ? i : rows.length;
          const tr = m.trace ?? {};
          // variants share the time grid when their durations match; else resample onto the first
          if (!time) time = tr.time;
          for (const k of ['q', 'error', 'voltage']) fam[k][idx] = resample(tr.time, tr[k], time);
          rows.push(v);
          redrawSoon();
          document.body.dataset.sweepDone = String(rows.length);
        } else if (m.finished) {
          redrawNow();
          $('sweep-count').textContent += ' finished';
          document.body.dataset.sweepFinished = '1';
        } else if (m.error) {
          throw new Error(m.error);
        }
      }, { signal: this.abort.signal });
    } catch (e) {
      $('sweep-error').textContent = e.name === 'AbortError' ? 'cancelled' : e.message;
    } finally {
      redrawNow();
      $('sweep-start').disabled = false;
      $('sweep-cancel').disabled = true;
    }
    // per variant, the joint of interest: sweep summary.json's variant objects
    const heads = ['variant', 'params', 'status', 'overshoot [%]', 'settling [s]', 'peak |V| [V]', 'e_ss simulated [rad]'];
    rows.sort((a, b) => (a.variant ?? 0) - (b.variant ?? 0));
    $('sweep-table').replaceChildren(table(heads, rows.map((r) => {
      const js = r.joints ?? [];
      const j = js[Math.min(Math.max(joint, 1), js.length) - 1] ?? {};
      const params = Object.entries(r.params ?? {}).map(([k, x]) => `${k} = ${x}`).join(', ');
      return [String(r.variant ?? ''), params, r.error ?? j.status ?? '–', fmt4(j.overshoot), fmt4(j.settling_time), fmt4(j.peak_voltage), fmt4(j.ess_simulated)];
    })));
  }
}

/** ys sampled at `ts`, read at `onto` (linear; null outside). */
function resample(ts, ys, onto) {
  if (!ts || !ys) return onto.map(() => null);
  if (ts === onto || (ts.length === onto.length && ts[ts.length - 1] === onto[onto.length - 1])) return ys;
  let j = 0;
  return onto.map((t) => {
    if (t < ts[0] || t > ts[ts.length - 1]) return null;
    while (j < ts.length - 2 && ts[j + 1] < t) j++;
    const f = (t - ts[j]) / (ts[j + 1] - ts[j] || 1);
    return ys[j] + f * (ys[j + 1] - ys[j]);
  });
}

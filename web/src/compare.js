// The compare panel: POST /api/compare → the errors and voltages of one joint under each
// controller, overlaid (traces at speed factor 1), and compare.json's table.
import { $, api, fmt4, table } from './api.js';
import { Plot } from './plots.js';

export class ComparePanel {
  constructor(lab) {
    this.lab = lab;
    this.e = new Plot($('cmp-e'), { xLabel: 't [s]', yLabel: 'e [rad]' });
    this.v = new Plot($('cmp-v'), { xLabel: 't [s]', yLabel: 'V [V]' });
    $('cmp-run').addEventListener('click', () => this.run());
  }

  async run() {
    $('cmp-error').textContent = '';
    $('cmp-run').disabled = true;
    try {
      const r = await api('/api/compare', {
        scenario: $('cmp-scenario').value.trim(),
        controllers: $('cmp-controllers').value.trim(),
        speeds: $('cmp-speeds').value.trim(),
      });
      const traces = r.traces ?? {};
      const names = Object.keys(traces);
      const n = Number($('cmp-joint').value) || 1;
      const first = traces[names[0]] ?? {};
      const col = (tr, kind) => {
        const key = Object.keys(tr).filter((c) => c.startsWith(`${kind}_`))[n - 1];
        return key ? tr[key] : null;
      };
      const t = first.time ?? [];
      const series = names.map((c) => ({ label: c }));
      const on = (tr, kind) => {
        const y = col(tr, kind);
        return y && y.length === t.length ? y : t.map(() => null);
      };
      this.e.setSeries(series, t, names.map((c) => on(traces[c], 'error')));
      this.v.setSeries(series, t, names.map((c) => on(traces[c], 'voltage')));
      // compare.json: the speed-1 runs, then the speed sweep
      const heads = ['controller', 'speed', 'max |e| [rad]', 'rms e [rad]', 'final |e| [rad]', 'peak |V| [V]', 'saturated'];
      const row = (x) => [x.controller ?? '', fmt4(x.speed), fmt4(x.max_error), fmt4(x.rms_error), fmt4(x.final_error), fmt4(x.peak_voltage), x.saturated_fraction === null || x.saturated_fraction === undefined ? '–' : `${fmt4(100 * x.saturated_fraction)} %`];
      const runs = [...(r.controllers ?? []), ...(r.speeds ?? []).filter((x) => x.speed !== 1)];
      $('cmp-table').replaceChildren(table(heads, runs.map(row)));
      document.body.dataset.compareDone = '1';
    } catch (e) {
      $('cmp-error').textContent = e.message;
    } finally {
      $('cmp-run').disabled = false;
    }
  }
}

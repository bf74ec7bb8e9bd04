// The page of `servolab lab`: four panels over the lab's JSON API (README, "The lab").
import { $, api, el } from './api.js';
import { DesignPanel } from './design.js';
import { SweepPanel } from './sweep.js';
import { ComparePanel } from './compare.js';
import { RobotPanel } from './robot.js';

const lab = { lastRun: null };
window.lab = lab; // for the end-to-end tests and the curious

async function main() {
  const models = await api('/api/models');
  lab.models = models;
  const sources = [...models.builtins.map((b) => (b.startsWith('builtin:') ? b : `builtin:${b}`)), ...models.models];
  const source = $('source');
  for (const s of sources) source.append(el('option', { value: s }, s));
  $('robot-model').replaceChildren(...sources.map((s) => el('option', { value: s }, s)));
  $('scenario-list').replaceChildren(...models.scenarios.map((s) => el('option', { value: s })));
  $('drives-list').replaceChildren(...(models.drives ?? []).map((s) => el('option', { value: s })));

  const init = models.initial ?? {};
  const firstScenario = init.scenario ?? models.scenarios.find((s) => s.includes('puma-pid-step')) ?? models.scenarios[0] ?? '';
  $('sweep-scenario').value = init.scenario ?? models.scenarios.find((s) => s.includes('puma-kd-sweep')) ?? firstScenario;
  $('cmp-scenario').value = init.scenario ?? models.scenarios.find((s) => s.endsWith('tracking.toml')) ?? firstScenario;

  lab.design = new DesignPanel(lab);
  lab.sweep = new SweepPanel(lab);
  lab.compare = new ComparePanel(lab);
  lab.robot = new RobotPanel(lab);

  if (init.model && sources.includes(init.model)) {
    source.value = init.model;
    $('robot-model').value = init.model;
  } else if (sources.includes('builtin:puma560')) {
    $('robot-model').value = 'builtin:puma560';
  }
  await lab.design.sourceChanged();
  await lab.robot.modelChanged();
  $('status').textContent = 'ready';
  document.body.dataset.ready = '1';
}

main().catch((e) => {
  $('status').textContent = `error: ${e.message}`;
  throw e;
});

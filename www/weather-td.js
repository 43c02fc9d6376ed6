// The weather criterion in the time domain, under the criteria card: IS Code 2.3 balances
// the gust's work against the righting energy on the GZ curve; this runs the same gust in
// the 4-DoF model (the core's `criteria` with `time_domain`: in still water with the form's
// roll damping and, when the form has a regular wave, in that wave), in a worker of its own
// with a Cancel, and shows the first swing and the largest roll beside the energy balance.
// Offered when the criteria have the weather criterion (the windage is given); a new
// criteria result (the form changed) clears an answer of other inputs. Only textContent
// reaches the page.
import { session } from './session.js';
import { Engine, Cancelled } from './engine.js';
import { explain, message, plainNames } from './messages.js';
import { readForm, fmt } from './form.js';
import { numberBox } from './results.js';

const $ = (id) => document.getElementById(id);
let engine = null;
/** The scenario (JSON) the shown answer is of. */
let shownOf = null;

/** Show or hide the block for a criteria result `c` (null: none yet, or an error). */
export function offerWeatherTimeDomain(c) {
  const box = $('weather-td');
  if (!box) return;
  box.hidden = !c?.weather;
  const now = JSON.stringify(readForm().scenario);
  if (shownOf !== null && shownOf !== now) {
    $('weather-td-numbers').replaceChildren();
    $('weather-td-notes').replaceChildren();
    $('weather-td-status').textContent = '';
    shownOf = null;
  }
}

/** What the runs found, in the page's words (`r` the core's weather_time_domain). */
function show(r) {
  const dl = $('weather-td-numbers');
  dl.replaceChildren();
  numberBox(dl, 'Energy balance (IS Code 2.3): area b matches area a at', r.area_balance_angle_deg, '°', { key: true });
  for (const [run, where] of [[r.still_water, 'still water'], [r.wave, 'the wave']]) {
    if (!run) continue;
    numberBox(dl, `First swing after the gust, in ${where}`, run.capsized ? 'capsizes' : run.dynamic_angle_deg, run.capsized ? '' : '°', { key: true, over: run.capsized, text: run.capsized });
    numberBox(dl, `Largest roll after the gust, in ${where}`, run.max_roll_deg, '°', { over: run.capsized });
  }
  numberBox(dl, 'Rolled to windward at the gust, φ0 − φ1', r.roll_back_heel_deg, '°');
  numberBox(dl, 'Gust lever lw2', r.gust_lever_m, 'm', { digits: 3 });
  numberBox(dl, 'End of area b, φ2', r.phi2_deg, '°');
  const notes = $('weather-td-notes');
  notes.replaceChildren();
  const lines = [];
  for (const [run, where] of [[r.still_water, 'In still water'], [r.wave, 'In the wave']]) {
    if (run) lines.push(`${where}${run.sea === 'still water' ? '' : ` (${run.sea})`}: ${run.angle_limits.summary}.`);
  }
  for (const t of [...lines, ...r.notes]) { const li = document.createElement('li'); li.textContent = plainNames(t); notes.append(li); }
}

/** Wire the button and its Cancel (once, at start-up). */
export function setupWeatherTimeDomain() {
  const run = $('run-weather-td');
  const cancel = $('cancel-weather-td');
  const st = $('weather-td-status');
  if (!run) return;
  run.addEventListener('click', async () => {
    const f = readForm();
    if (f.errors.length) { st.textContent = 'Check the highlighted fields first.'; return; }
    run.disabled = true;
    cancel.disabled = false;
    st.className = 'ana-status busy';
    st.textContent = 'Running the gust in the time domain…';
    const t0 = performance.now();
    try {
      engine = engine && !engine.dead ? engine : new Engine(session.module, 'weather');
      const c = await engine.call('criteriaTimeDomain', { scenario: f.scenario });
      if (!c.weather_time_domain) throw new Error('the weather criterion needs the windage (criteria.windage_area_m2 and windage_height_m)');
      show(c.weather_time_domain);
      shownOf = JSON.stringify(f.scenario);
      st.className = 'ana-status';
      st.textContent = `Done in ${fmt((performance.now() - t0) / 1000, 1)} s.`;
    } catch (e) {
      st.className = 'ana-status';
      st.textContent = e instanceof Cancelled ? 'Cancelled.' : `Could not run it: ${explain(message(e)).text}`;
    } finally {
      run.disabled = false;
      cancel.disabled = true;
    }
  });
  cancel.addEventListener('click', () => { engine?.terminate(); engine = null; });
}

// Guided cases for students: the paper's runs in one click each (Acanfora & Cirillo 2017 on
// DTMB 5415, the page's default ship and loading), each with what to look for and the
// paper's value beside heelwave's once it has run. The paper's values are those of
// validation/VALIDATION.md (where the differences are discussed). A case is written into the
// form like a link (so it can be changed and shared afterwards) and run.
import { session } from './session.js';
import { deepMerge } from './schema.js';
import { writeForm, fmt } from './form.js';
import { onChange, runSimulate, runSweep } from './runs.js';
import { showNotice } from './messages.js';

const $ = (id) => document.getElementById(id);
const HEAD = 180;
const FOLLOWING = 0;
const wave = (heading, steepness, omega = 0.6283) => ({ omega_rad_s: omega, height_m: null, steepness, heading_deg: heading });
const deg = (v) => `${fmt(v, 2)}°`;

/**
 * What a sweep shows, said from its own numbers (so the text cannot contradict the chart):
 * where along the hull the crest gives the largest and the smallest dynamic angle, the angle
 * with the crest nearest amidships (x/Lpp = 0.5), and how they stand to the still-water
 * energy balance.
 */
export function sweepReading(sw) {
  const pts = sw.crest_position.map((c, i) => [c, sw.dynamic_angle_deg[i]]).filter(([, a]) => a !== null);
  if (!pts.length) return 'no crest position gave a dynamic angle (every run capsized or found no peak).';
  const [cMax, aMax] = pts.reduce((m, p) => (p[1] > m[1] ? p : m));
  const [cMin, aMin] = pts.reduce((m, p) => (p[1] < m[1] ? p : m));
  const [cMid, aMid] = pts.reduce((m, p) => (Math.abs(p[0] - 0.5) < Math.abs(m[0] - 0.5) ? p : m));
  const ref = sw.energy_balance_dynamic_angle_deg;
  const vs = (a) => (ref == null ? '' : a > ref + 0.05 ? ` (above the still-water ${deg(ref)})` : a < ref - 0.05 ? ` (under the still-water ${deg(ref)})` : ` (the still-water ${deg(ref)})`);
  return `largest dynamic angle ${deg(aMax)}${vs(aMax)} with the crest at x/Lpp = ${fmt(cMax, 2)} at the onset; `
    + `smallest ${deg(aMin)} at ${fmt(cMin, 2)}; with the crest amidships (x/Lpp = ${fmt(cMid, 2)}) ${deg(aMid)}${vs(aMid)}.`;
}

/** What a simulation shows, from its numbers: the first peak against the still-water energy balance. */
export function simReading(sim) {
  const ref = sim.energy_balance_dynamic_angle_deg;
  const d = sim.dynamic_angle_deg;
  const vs = ref == null ? '' : d > ref + 0.05 ? `, above the still-water energy balance ${deg(ref)}` : d < ref - 0.05 ? `, under the still-water energy balance ${deg(ref)}` : `, the still-water energy balance's ${deg(ref)}`;
  return `first peak ${deg(d)}${vs}; largest roll ${deg(sim.max_roll_deg)}${sim.capsized ? '; the ship capsized' : ''}.`;
}

/** The cases: scenario and page choices over the page's default, the run, what to look at. */
export const CASES = [
  {
    id: 'still', title: 'Still water: the rules’ case',
    scenario: { wave: null, duration_s: 60 }, run: 'simulate',
    look: 'The lever is sized for a 30° dynamic angle by the still-water energy balance. Compare the simulated first peak with it: roll damping and the energy taken by heave and pitch act on the simulated roll, not on the energy balance.',
    paper: 'slightly under 30° (< 30°)',
  },
  {
    id: 'table2', title: 'Table 2: transient roll, head sea, V = 0, ω = 0.6283 rad/s',
    scenario: { wave: wave(HEAD, 0.02), heeling: { phase_at_g_deg: 180 }, duration_s: 150 }, run: 'simulate',
    look: 'The moment is switched on with the trough at G. Look for the roll beating between the natural roll period and the encounter period: the roll spectrum (Analyses) shows the two peaks, as the paper’s Fig. 11.',
    paper: 'transient of Fig. 10 (no single value)',
  },
  {
    id: 'head', title: 'Head sea sweep, 7.8 m/s, H = λ/50 (Figs. 13–14)',
    scenario: { wave: wave(HEAD, 0.02), speed_m_s: 7.8 }, run: 'sweep',
    look: 'In head sea the crest passes the hull quickly: see how far the dynamic angle moves from the still-water value as the crest position at the onset changes.',
    paper: 'peak under 30°',
  },
  {
    id: 'following', title: 'Following sea sweep, 7.8 m/s, H = λ/50 (Fig. 15)',
    scenario: { wave: wave(FOLLOWING, 0.02), speed_m_s: 7.8 }, run: 'sweep',
    look: 'In following sea the crest stays along the hull for long, and the righting lever depends on where it is: see where along the hull the crest gives the largest dynamic angle, and how it stands to the still-water value.',
    paper: 'peak ≈ 34°',
  },
  {
    id: 'following40', title: 'Following sea sweep, 7.8 m/s, H = λ/40 (Fig. 16)',
    scenario: { wave: wave(FOLLOWING, 0.025), speed_m_s: 7.8 }, run: 'sweep',
    look: 'A steeper wave, the same speed: compare the peak over the crest position with the λ/50 sweep. heelwave’s strip theory damps heave and pitch more than the paper’s model; VALIDATION.md discusses the gap.',
    paper: 'peak ≈ 40°',
  },
  {
    id: 'pulse', title: 'A pulse of two roll periods, head sea, V = 0 (Fig. 19)',
    scenario: { wave: wave(HEAD, 0.02, 0.5712), heeling: { shape: 'pulse', pulse_roll_periods: 2 }, duration_s: 100 }, run: 'simulate',
    look: 'The moment is switched off after two natural roll periods (a gust): watch the ship swing back through upright and the roll decay in the wave.',
    paper: 'response of Fig. 19 (no single value)',
  },
];

/** Load case `c` into the form and run it; the result line gets the paper's and heelwave's values. */
export async function runCase(c) {
  if (session.busy) return;
  const s = deepMerge(session.pageDefault, c.scenario);
  const notes = writeForm(s, session.defaultUi, {});
  if (notes.length) showNotice(notes);
  onChange();
  const out = $(`guided-${c.id}-result`);
  out.textContent = 'Running…';
  const result = () => (c.run === 'sweep' ? session.lastSweep : session.sim);
  const before = result();
  if (c.run === 'sweep') await runSweep(); else await runSimulate();
  const ok = result() && result() !== before;
  out.textContent = ok ? `paper: ${c.paper} · heelwave: ${c.run === 'sweep' ? sweepReading(result()) : simReading(result())}` : 'Not run: see the status line.';
}

/** Fill the guided cases' list. */
export function setupGuided() {
  const ul = $('guided-list');
  for (const c of CASES) {
    const li = document.createElement('li');
    const b = document.createElement('button');
    b.type = 'button';
    b.id = `guided-${c.id}`;
    b.textContent = c.title;
    b.addEventListener('click', () => runCase(c));
    const look = document.createElement('p');
    look.className = 'info';
    look.textContent = c.look;
    const res = document.createElement('p');
    res.className = 'guided-result';
    res.id = `guided-${c.id}-result`;
    res.setAttribute('aria-live', 'polite');
    li.append(b, look, res);
    ul.append(li);
  }
}

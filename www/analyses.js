// The "Analyses" section of the page (issue 6): GM in the wave against the crest position,
// the amplitude spectrum of the transient roll, the Ince–Strutt (Mathieu) chart with the
// ship's operating point, and the roll-decay fit of α and β. Every computation runs in a
// worker of its own (engine.js, worker.js) so the page never freezes; the charts are drawn
// on this thread by the Rust chart functions (charts.js). Errors are shown next to the button
// that asked; user data only reaches the page through textContent.
import { Engine, Cancelled } from './engine.js';
import * as charts from './charts.js';
import { explain } from './messages.js';
import { setBusyButton } from './sea-needs.js';

const $ = (id) => document.getElementById(id);
const EMPTY = {
  gm: 'Press “Compute GM in the wave” to see GM against the crest position',
  spectrum: 'Press “Compute the roll spectrum” to see the spectrum of the roll',
  mathieu: 'Press “Compute the Mathieu chart” to see the Ince–Strutt chart',
  decay: 'Paste or load a decay record and press Fit',
};
const TABS = [
  { tab: 'tab-gm', panel: 'panel-gm', canvas: 'chart-gm-wave' },
  { tab: 'tab-spectrum', panel: 'panel-spectrum', canvas: 'chart-spectrum' },
  { tab: 'tab-mathieu', panel: 'panel-mathieu', canvas: 'chart-mathieu' },
  { tab: 'tab-decay', panel: 'panel-decay', canvas: 'chart-decay' },
  { tab: 'tab-prob', panel: 'panel-prob', canvas: ['chart-prob-hist', 'chart-prob-exceed', 'chart-prob-conv'] },
  { tab: 'tab-rollstats', panel: 'panel-rollstats', canvas: ['chart-rollstats'] },
];

/** Bytes of a string in UTF-8 (what the core counts), without encoding a copy of it. */
export function utf8Length(text) {
  let n = 0;
  for (let i = 0; i < text.length; i++) {
    const c = text.charCodeAt(i);
    if (c < 0x80) n += 1;
    else if (c < 0x800) n += 2;
    else if (c >= 0xd800 && c < 0xdc00 && i + 1 < text.length) { n += 4; i++; } else n += 3;
  }
  return n;
}

function message(e) {
  return e && e.message ? e.message : String(e);
}

/**
 * Wire the section. `ctx` gives: module (the compiled core), currentCase() → {scenario,
 * errors} of the form, applyDamping(alpha, beta) to write the damping fields, fmt(v, digits)
 * and numberBox(dl, label, value, unit, opts) of the page, limits (the core's `limits()`:
 * a decay record's caps).
 */
export function setupAnalyses(ctx) {
  setupTabs();
  const a = analysisRunner(ctx);
  setupGm(ctx, a);
  setupSpectrum(ctx, a);
  setupMathieu(ctx, a);
  setupDecay(ctx, a);
}

/** The tabs (the WAI-ARIA tabs pattern) and the charts' placeholders. */
function setupTabs() {
  function select(i, focus = false) {
    TABS.forEach((t, k) => {
      const on = k === i;
      const tab = $(t.tab);
      tab.setAttribute('aria-selected', String(on));
      tab.tabIndex = on ? 0 : -1;
      $(t.panel).hidden = !on;
    });
    if (focus) $(TABS[i].tab).focus();
    for (const c of [TABS[i].canvas].flat()) charts.redraw(c);
  }
  TABS.forEach((t, i) => {
    $(t.tab).addEventListener('click', () => select(i));
    $(t.tab).addEventListener('keydown', (e) => {
      const n = TABS.length;
      const to = { ArrowRight: (i + 1) % n, ArrowLeft: (i + n - 1) % n, Home: 0, End: n - 1 }[e.key];
      if (to === undefined) return;
      e.preventDefault();
      select(to, true);
    });
  });

  for (const [k, id] of [['gm', 'chart-gm-wave'], ['spectrum', 'chart-spectrum'], ['mathieu', 'chart-mathieu'], ['decay', 'chart-decay']]) {
    charts.draw(id, null, EMPTY[k]);
  }

}

/**
 * What every analysis shares: its worker, the case its result shows (marked stale when the
 * form changes), running one (`run`) and the form's scenario for it (`scenarioFor`).
 */
function analysisRunner(ctx) {
  let engine = null;
  const eng = () => (engine && !engine.dead ? engine : (engine = new Engine(ctx.module, 'analyses')));
  const CANVAS = { gm: 'chart-gm-wave', spectrum: 'chart-spectrum', mathieu: 'chart-mathieu', decay: 'chart-decay' };
  const shownFor = new Map(); // analysis → the scenario (JSON) its result shows

  /** Say so when the form no longer holds the case an analysis's result is for. */
  function markStale() {
    const f = ctx.currentCase();
    const now = JSON.stringify(f.scenario);
    for (const [name, was] of shownFor) {
      const st = $(`${name}-status`);
      if (st.classList.contains('busy')) continue;
      if (was !== now) st.textContent = 'The inputs changed since: compute again for the current case.';
      else if (st.dataset.done) st.textContent = st.dataset.done;
    }
  }
  const form = $('form');
  for (const ev of ['input', 'change']) form.addEventListener(ev, () => setTimeout(markStale, 0));

  /** Run `kind` for the analysis `name` with its button, status, message and numbers. */
  async function run(name, kind, payload, label, show) {
    const button = $(`run-${name}`);
    const st = $(`${name}-status`);
    const msg = $(`${name}-msg`);
    if (button.disabled) return;
    msg.textContent = '';
    setBusyButton(button, true);
    st.className = 'ana-status busy';
    st.textContent = label;
    const t0 = performance.now();
    try {
      const r = await eng().call(kind, payload);
      show(r);
      st.className = 'ana-status';
      st.dataset.done = `Done in ${ctx.fmt((performance.now() - t0) / 1000, 1)} s.`;
      st.textContent = st.dataset.done;
      if (payload.scenario) shownFor.set(name, JSON.stringify(payload.scenario));
    } catch (e) {
      st.className = 'ana-status';
      st.textContent = '';
      if (e instanceof Cancelled) msg.textContent = 'Stopped.';
      else {
        const x = explain(message(e));
        msg.textContent = x.text;
        msg.title = x.precise !== x.text ? `heelwave core: ${x.precise}` : '';
      }
      // No result for this case: the last one must not look like it.
      shownFor.delete(name);
      $(`${name}-numbers`).replaceChildren();
      if (name === 'mathieu') $('mathieu-verdict').hidden = true;
      if (name !== 'decay') charts.draw(CANVAS[name], null, 'No result: see the message above the chart');
      return e;
    } finally {
      setBusyButton(button, false);
    }
    return null;
  }

  /** The form's scenario, or null with the reason shown next to the analysis's button. */
  function scenarioFor(name) {
    const f = ctx.currentCase();
    if (f.errors.length) {
      $(`${name}-msg`).textContent = `Check the highlighted fields of the form first: ${f.errors.map(([, m]) => m).join('; ')}.`;
      return null;
    }
    return f.scenario;
  }

  return { run, scenarioFor, markStale };
}

/** GM in waves against the crest position. */
function setupGm(ctx, { run, scenarioFor }) {
  $('run-gm').addEventListener('click', () => {
    const scenario = scenarioFor('gm');
    if (!scenario) return;
    run('gm', 'gmWave', { scenario, options: { from: 0, to: 1, step: 0.05 } }, 'Balancing the ship on the wave at 21 crest positions…', (r) => {
      const dl = $('gm-numbers');
      dl.replaceChildren();
      ctx.numberBox(dl, 'GM smallest', r.gm_min_m, 'm', { digits: 3, key: true });
      ctx.numberBox(dl, 'GM largest', r.gm_max_m, 'm', { digits: 3, key: true });
      ctx.numberBox(dl, 'GM range', r.gm_max_m - r.gm_min_m, 'm', { digits: 3 });
      ctx.numberBox(dl, 'Still-water GM', r.gm_still_water_m, 'm', { digits: 3 });
      const iMin = r.gm_m.indexOf(r.gm_min_m);
      const iMax = r.gm_m.indexOf(r.gm_max_m);
      if (iMin >= 0) ctx.numberBox(dl, 'Smallest with the crest at', r.crest_position[iMin], 'x/Lpp', { digits: 2 });
      if (iMax >= 0) ctx.numberBox(dl, 'Largest with the crest at', r.crest_position[iMax], 'x/Lpp', { digits: 2 });
      charts.draw('chart-gm-wave', { gm: r }, EMPTY.gm);
    });
  });

}

/** The amplitude spectrum of the transient roll. */
function setupSpectrum(ctx, { run, scenarioFor }) {
  $('run-spectrum').addEventListener('click', () => {
    const scenario = scenarioFor('spectrum');
    if (!scenario) return;
    run('spectrum', 'spectrum', { scenario }, 'Simulating the case and transforming the roll…', (r) => {
      const dl = $('spectrum-numbers');
      dl.replaceChildren();
      ctx.numberBox(dl, 'Natural roll frequency ω_n', r.natural_roll_frequency_rad_s, 'rad/s', { digits: 4, key: true });
      ctx.numberBox(dl, 'Encounter frequency ω_e', r.encounter_frequency_rad_s, 'rad/s', { digits: 4, key: true });
      const peaks = [...r.peaks].filter((p) => p[0] > 1e-6).sort((a, b) => b[1] - a[1]);
      peaks.slice(0, 2).forEach((p, k) => {
        ctx.numberBox(dl, `${k ? 'Second' : 'Largest'} peak at ${ctx.fmt(p[0], 4)} rad/s`, p[1], '°', { digits: 2 });
      });
      ctx.numberBox(dl, 'Resolution Δω', r.d_omega, 'rad/s', { digits: 4 });
      charts.draw('chart-spectrum', { spectrum: r }, EMPTY.spectrum);
    });
  });

}

/** The Ince–Strutt (Mathieu) chart with the ship's point. */
function setupMathieu(ctx, { run, scenarioFor }) {
  $('run-mathieu').addEventListener('click', () => {
    const scenario = scenarioFor('mathieu');
    if (!scenario) return;
    $('mathieu-verdict').hidden = true;
    run('mathieu', 'mathieu', { scenario }, 'Integrating the Mathieu equation on a 101 × 41 grid…', (r) => {
      const p = r.operating_point;
      const v = $('mathieu-verdict');
      v.hidden = false;
      v.className = `verdict ${p.stable ? 'good' : 'bad'}`;
      // Which GM in the wave the point stands on (the core says: hydrostatic below the local surface).
      const on = r.pressure === 'stretched' ? 'the time domain’s stretched wave pressure (Smith effect)' : 'the hydrostatic pressure below the local wave surface (no Smith effect), as “GM in waves”';
      v.textContent = `The ship is ${p.verdict}. Its GM in the wave is taken with ${on}.`;
      const dl = $('mathieu-numbers');
      dl.replaceChildren();
      ctx.numberBox(dl, 'δ = (ω_n/ω_e)²', p.delta, '', { digits: 4, key: true });
      ctx.numberBox(dl, 'ε', p.epsilon, '', { digits: 4, key: true });
      ctx.numberBox(dl, 'Damping μ = α/ω_e', p.damping, '', { digits: 4 });
      ctx.numberBox(dl, 'Mean GM in the wave', r.gm_mean_m, 'm', { digits: 3 });
      ctx.numberBox(dl, 'GM amplitude', r.gm_amplitude_m, 'm', { digits: 3 });
      ctx.numberBox(dl, 'Encounter frequency', r.encounter_frequency_rad_s, 'rad/s', { digits: 4 });
      charts.draw('chart-mathieu', { mathieu: r }, EMPTY.mathieu);
    });
  });

}

/** The roll-decay fit of α and β: the record's box, the fit, its use in the form, a file. */
function setupDecay(ctx, a) {
  const csv = $('decay-csv');
  const cap = ctx.limits.decay_csv;
  const setCsvInvalid = (bad) => {
    if (bad) csv.setAttribute('aria-invalid', 'true');
    else csv.removeAttribute('aria-invalid');
  };
  /** The reason a record is refused before it is sent to the core, or null. */
  const tooLarge = (text) => {
    if (text.length * 3 <= cap.bytes) return null;
    const bytes = text.length > cap.bytes ? text.length : utf8Length(text);
    return bytes > cap.bytes
      ? `This record is ${ctx.fmt(bytes / 1e6, 1)} MB: a decay record may be up to ${ctx.fmt(cap.bytes / 1e6, 1)} MB (${cap.why}); resample it (a decay test lasts 10–20 roll periods).`
      : null;
  };
  const box = { csv, cap, setCsvInvalid, tooLarge };
  wireDecayBox(box);
  wireDecayFit(ctx, a, box);
  wireDecayFile(ctx, box);
}

/** The record's box: a paste or an edit above the core's cap is refused. */
function wireDecayBox({ csv, setCsvInvalid, tooLarge }) {
  // A paste is checked before the browser puts it into the box (laying out megabytes of
  // text in a textarea alone takes tens of seconds): above the cap it is refused whole.
  csv.addEventListener('paste', (e) => {
    const pasted = e.clipboardData?.getData('text') ?? '';
    const start = csv.selectionStart ?? csv.value.length;
    const end = csv.selectionEnd ?? csv.value.length;
    const why = tooLarge(csv.value.slice(0, start) + pasted + csv.value.slice(end));
    if (!why) return;
    e.preventDefault();
    $('decay-msg').textContent = `Not pasted: ${why.replace(/^This record/, 'the record')}`;
    setCsvInvalid(true);
  });
  csv.addEventListener('input', () => {
    const why = tooLarge(csv.value);
    $('decay-msg').textContent = why || '';
    setCsvInvalid(!!why);
  });
}

/** Fit α and β to the record (the core's decayFit) and offer them to the form. */
function wireDecayFit(ctx, { run, markStale }, { csv, setCsvInvalid, tooLarge }) {
  let fit = null;
  $('run-decay').addEventListener('click', async () => {
    const text = csv.value;
    const why = tooLarge(text);
    if (why) {
      $('decay-msg').textContent = why;
      setCsvInvalid(true);
      return;
    }
    if (!text.trim()) {
      $('decay-msg').textContent = 'Paste a record (time s, roll deg) or load a CSV file first.';
      setCsvInvalid(true);
      csv.focus();
      return;
    }
    setCsvInvalid(false);
    fit = null;
    $('decay-use').disabled = true;
    $('decay-numbers').replaceChildren();
    const e = await run('decay', 'decayFit', { csv: text }, 'Fitting α and β to the record…', (r) => {
      fit = r;
      const dl = $('decay-numbers');
      ctx.numberBox(dl, 'Linear damping α', r.alpha_per_s, '1/s', { digits: 5, key: true });
      ctx.numberBox(dl, 'Quadratic damping β', r.beta_per_rad, '1/rad', { digits: 4, key: true });
      ctx.numberBox(dl, 'Natural period', r.period_s, 's', { digits: 3 });
      ctx.numberBox(dl, 'RMS residual', r.rms_residual_deg, '°', { digits: 4 });
      ctx.numberBox(dl, 'Roll extrema used', `${r.peaks.length}`, '', { text: true });
      $('decay-use').disabled = false;
      charts.draw('chart-decay', { csv: text, fit: r }, EMPTY.decay);
    });
    if (e && !(e instanceof Cancelled)) {
      setCsvInvalid(true);
      // A record that reads but cannot be fitted is still drawn; one that does not read is not.
      if (/decay_csv/.test(message(e))) charts.draw('chart-decay', null, 'No record to draw: see the message above the chart');
      else charts.draw('chart-decay', { csv: text, fit: null }, EMPTY.decay);
    }
  });
  $('decay-use').addEventListener('click', () => {
    if (!fit) return;
    ctx.applyDamping(fit.alpha_per_s, fit.beta_per_rad);
    markStale();
    $('decay-status').textContent = `α = ${ctx.fmt(fit.alpha_per_s, 5)} 1/s and β = ${ctx.fmt(fit.beta_per_rad, 4)} 1/rad written into the damping fields of the form.`;
  });
}

/** A record from a CSV file, within the cap. */
function wireDecayFile(ctx, { csv, cap, setCsvInvalid }) {
  const file = $('decay-file');
  $('decay-choose').addEventListener('click', () => file.click());
  file.addEventListener('change', async () => {
    const f = file.files[0];
    file.value = '';
    if (!f) return;
    $('decay-msg').textContent = '';
    if (f.size > cap.bytes) {
      $('decay-msg').textContent = `${f.name} is ${ctx.fmt(f.size / 1e6, 1)} MB: a decay record may be up to ${ctx.fmt(cap.bytes / 1e6, 1)} MB (${cap.why}).`;
      return;
    }
    try {
      csv.value = await f.text();
      setCsvInvalid(false);
      $('decay-status').className = 'ana-status';
      $('decay-status').textContent = `${f.name} loaded (${csv.value.split('\n').length} lines): press Fit.`;
    } catch (e) {
      $('decay-msg').textContent = `${f.name} could not be read: ${message(e)}`;
    }
  });
}

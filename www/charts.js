// Drawing the charts: the Rust functions of src/plot (plotters-canvas) draw into the
// canvases at their device-pixel size with a scale for text and lines, so that the charts
// are sharp on 2× screens and readable on phones. The last data of each chart is kept to
// redraw it when the layout changes size. The charts of the first answer are drawn by the
// first module (pkg/first/); the others (analyses, sea-state statistics) by the whole module
// (pkg/), instantiated on this thread the first time one of them is drawn.
import * as hw from './pkg/first/heelwave.js';
import { compileExtras } from './engine.js';
import { saveBlob } from './downloads.js';

/** The whole module's glue once it is instantiated here (null before). */
let whole = null;
let wholeLoading = null;
function loadWhole() {
  wholeLoading ??= Promise.all([import('./pkg/heelwave.js'), compileExtras()])
    .then(async ([glue, module]) => { await glue.default({ module_or_path: module }); whole = glue; })
    .catch((e) => { wholeLoading = null; throw e; });
  return wholeLoading;
}

const last = new Map();

/** Size a canvas to its CSS box in device pixels; returns the scale to draw with. */
function fit(canvas) {
  const r = canvas.getBoundingClientRect();
  if (r.width < 10 || r.height < 10) return null;
  const dpr = Math.min(window.devicePixelRatio || 1, 3);
  const w = Math.round(r.width * dpr);
  const h = Math.round(r.height * dpr);
  if (canvas.width !== w) canvas.width = w;
  if (canvas.height !== h) canvas.height = h;
  // Text at 13 px reads well from ~700 px wide charts; a little smaller on a phone.
  const k = Math.min(1.1, Math.max(0.8, r.width / 720));
  return dpr * k;
}

/** A chart with nothing to show yet: a frame and a line of text saying what to do. */
function placeholder(canvas, text, scale) {
  const ctx = canvas.getContext('2d');
  ctx.fillStyle = '#fff';
  ctx.fillRect(0, 0, canvas.width, canvas.height);
  ctx.strokeStyle = '#c8d0d8';
  ctx.lineWidth = Math.max(1, scale);
  ctx.setLineDash([6 * scale, 4 * scale]);
  const m = 12 * scale;
  ctx.strokeRect(m, m, canvas.width - 2 * m, canvas.height - 2 * m);
  ctx.setLineDash([]);
  ctx.fillStyle = '#56646f';
  ctx.font = `${15 * scale}px sans-serif`;
  ctx.textAlign = 'center';
  ctx.textBaseline = 'middle';
  ctx.fillText(text, canvas.width / 2, canvas.height / 2, canvas.width - 4 * m);
}

/** The charts drawn by the whole module. */
const WHOLE = new Set(['chart-gm-wave', 'chart-spectrum', 'chart-mathieu', 'chart-decay', 'chart-sea',
  'chart-prob-hist', 'chart-prob-exceed', 'chart-prob-conv', 'chart-rollstats']);

const drawers = {
  'chart-roll': (id, d, s) => hw.drawRoll(id, d.sim, s),
  'chart-motions': (id, d, s) => hw.drawMotions(id, d.sim, s),
  'chart-sweep': (id, d, s) => hw.drawSweep(id, d.runs, s),
  'chart-gz': (id, d, s) => hw.drawGzStyled(id, d.gz, d.heeling, s),
  'chart-profile': (id, d, s) => hw.drawWaveProfile(id, d.sim, d.hydro, d.outline, s),
  'chart-gm-wave': (id, d, s) => whole.drawGmWave(id, d.gm, s),
  'chart-spectrum': (id, d, s) => whole.drawSpectrum(id, d.spectrum, s),
  'chart-mathieu': (id, d, s) => whole.drawMathieu(id, d.mathieu, s),
  'chart-decay': (id, d, s) => whole.drawDecayFit(id, d.csv, d.fit, s),
  'chart-sea': (id, d, s) => whole.drawSeaRecord(id, d.sim, s),
  'chart-prob-hist': (id, d, s) => whole.drawAngleHistogram(id, d.p, s),
  'chart-prob-exceed': (id, d, s) => whole.drawExceedance(id, d.p, s),
  'chart-prob-conv': (id, d, s) => whole.drawConvergence(id, d.p, s),
  'chart-rollstats': (id, d, s) => whole.drawRollMaxima(id, d.r, s),
};

/** Draw chart `id` from `data` (null: the placeholder `empty`). Errors go to the console. */
export function draw(id, data, empty) {
  last.set(id, { data, empty });
  const canvas = document.getElementById(id);
  if (!canvas) return;
  // What the chart says when it shows no data (also for readers and tests): its placeholder.
  if (data) delete canvas.dataset.empty; else canvas.dataset.empty = empty;
  const scale = fit(canvas);
  if (scale === null) return; // hidden: drawn when shown
  if (!data) { placeholder(canvas, empty, scale); return; }
  if (WHOLE.has(id) && !whole) {
    placeholder(canvas, 'Drawing…', scale);
    loadWhole().then(() => redraw(id), (e) => placeholder(canvas, `This chart could not be drawn: ${e && e.message ? e.message : e}`, scale));
    return;
  }
  try {
    drawers[id](id, data, scale);
  } catch (e) {
    placeholder(canvas, `This chart could not be drawn: ${e && e.message ? e.message : e}`, scale);
  }
}

export function redrawAll() {
  for (const [id, { data, empty }] of last) draw(id, data, empty);
}

export function redraw(id) {
  const v = last.get(id);
  if (v) draw(id, v.data, v.empty);
}

/**
 * Redraw when the charts change size (debounced): when a canvas's box no longer matches the
 * pixels it was drawn at (fit). The observer's first report of every canvas (made when
 * observing starts) thus redraws nothing that was drawn at its size already: redrawing all
 * the charts then cost the page's start a second drawing of each.
 */
export function watchResize(container) {
  let timer = 0;
  const ro = new ResizeObserver((entries) => {
    const dpr = Math.min(window.devicePixelRatio || 1, 3);
    let changed = false;
    for (const e of entries) {
      const box = e.borderBoxSize?.[0];
      const w = box ? box.inlineSize : e.contentRect.width;
      const h = box ? box.blockSize : e.contentRect.height;
      if (!last.has(e.target.id) || w < 10 || h < 10) continue; // not drawn here, or hidden
      if (e.target.width !== Math.round(w * dpr) || e.target.height !== Math.round(h * dpr)) changed = true;
    }
    if (!changed) return;
    clearTimeout(timer);
    timer = setTimeout(redrawAll, 120);
  });
  for (const c of container.querySelectorAll('canvas')) ro.observe(c);
}

/**
 * Save a canvas as a PNG file with a caption strip below the chart saying which case it
 * shows (`caption`, one line, wrapped to two when long), so a chart taken away keeps its case.
 */
export function downloadPng(id, name, caption = '') {
  const canvas = document.getElementById(id);
  const out = document.createElement('canvas');
  const scale = Math.max(1, canvas.width / 900);
  const font = Math.round(13 * scale);
  const ctx0 = out.getContext('2d');
  ctx0.font = `${font}px sans-serif`;
  const lines = wrap(ctx0, caption, canvas.width - 2 * font);
  const strip = caption ? Math.round(font * (0.8 + 1.35 * lines.length)) : 0;
  out.width = canvas.width;
  out.height = canvas.height + strip;
  const ctx = out.getContext('2d');
  ctx.fillStyle = '#fff';
  ctx.fillRect(0, 0, out.width, out.height);
  ctx.drawImage(canvas, 0, 0);
  ctx.fillStyle = '#33414d';
  ctx.font = `${font}px sans-serif`;
  ctx.textBaseline = 'top';
  lines.forEach((l, i) => ctx.fillText(l, font, canvas.height + Math.round(font * (0.4 + 1.35 * i))));
  out.dataset.caption = caption;
  out.toBlob((blob) => {
    if (blob) saveBlob(blob, `heelwave-${name}.png`);
  }, 'image/png');
}

/** Split `text` into at most two lines that fit `width` (the second cut with an ellipsis). */
function wrap(ctx, text, width) {
  if (!text) return [];
  if (ctx.measureText(text).width <= width) return [text];
  const words = text.split(' ');
  let first = '';
  let i = 0;
  for (; i < words.length; i++) {
    const next = first ? `${first} ${words[i]}` : words[i];
    if (ctx.measureText(next).width > width) break;
    first = next;
  }
  let second = words.slice(i).join(' ');
  while (second && ctx.measureText(`${second}…`).width > width) second = second.slice(0, -1);
  return [first, second.length < words.slice(i).join(' ').length ? `${second}…` : second];
}


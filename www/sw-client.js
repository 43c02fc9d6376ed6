// The page's side of the service worker (sw.js): registers it on a built site, says in the
// footer when the page works offline, and shows a prompt when a newer build has been
// installed. The new build runs only when the user accepts: then the new worker takes over and
// every heelwave tab reloads at once, so no page keeps running with another build's module.
// "Later" keeps this build (the prompt comes back on the next visit). The case and the kept
// sweeps survive the reload (URL and localStorage, state.js).
//
// scripts/build-site.sh stamps the build id into <meta name="heelwave-build">; the development
// page (www/ served as it is, "dev") registers no service worker.

const BUILD = document.querySelector('meta[name="heelwave-build"]')?.content || 'dev';
const UPDATE_CHECK_MS = 60 * 60 * 1000;

const footerBuild = () => document.getElementById('build');

function say(text) {
  const el = footerBuild();
  if (el) el.textContent = text;
}

/** The build id of a service worker (it answers on a MessageChannel), or null. */
function buildOf(worker, timeoutMs = 3000) {
  return new Promise((resolve) => {
    const channel = new MessageChannel();
    const timer = setTimeout(() => resolve(null), timeoutMs);
    channel.port1.onmessage = (ev) => { clearTimeout(timer); resolve(ev.data?.id ?? null); };
    worker.postMessage({ type: 'build' }, [channel.port2]);
  });
}

let prompted = null;

async function offerUpdate(worker) {
  if (prompted === worker) return;
  prompted = worker;
  const next = await buildOf(worker);
  const box = document.getElementById('update');
  const reload = document.getElementById('update-reload');
  const later = document.getElementById('update-later');
  document.getElementById('update-build').textContent = next
    ? `New: build ${next}. This page: build ${BUILD}.` : `This page: build ${BUILD}.`;
  reload.disabled = false;
  later.disabled = false;
  reload.textContent = 'Reload now';
  reload.onclick = () => {
    reload.disabled = true;
    later.disabled = true;
    reload.textContent = 'Updating…';
    worker.postMessage({ type: 'activate-update' });
  };
  later.onclick = () => { box.hidden = true; };
  box.hidden = false;
  // Announced, not focused: the user may be typing.
  document.getElementById('update-live').textContent = 'A new version of heelwave is ready: Reload now or Later, at the bottom of the page.';
}

/** A worker that finished installing while a page of an older build is in control. */
function watch(worker) {
  const check = () => {
    if (worker.state === 'installed' && navigator.serviceWorker.controller) offerUpdate(worker);
  };
  worker.addEventListener('statechange', check);
  check();
}

async function start() {
  const container = navigator.serviceWorker;
  let controlled = Boolean(container.controller);
  let reloading = false;
  container.addEventListener('controllerchange', () => {
    // From no worker to this build's (the first visit's claim): nothing to do. From one build
    // to another (accepted here or in another tab): reload, so the page is the new build.
    if (controlled && !reloading) {
      reloading = true;
      location.reload();
    }
    controlled = true;
    showOffline();
  });

  const reg = await container.register('sw.js', { updateViaCache: 'none' });
  if (reg.waiting) watch(reg.waiting);
  reg.addEventListener('updatefound', () => { if (reg.installing) watch(reg.installing); });

  const ready = await container.ready;
  if (!container.controller && ready.active && (await buildOf(ready.active)) === BUILD) {
    ready.active.postMessage({ type: 'claim' });
  }
  showOffline();

  // A page left open for days (a bridge PC) still hears of new builds.
  const update = () => { if (navigator.onLine) reg.update().catch(() => {}); };
  setInterval(update, UPDATE_CHECK_MS);
  document.addEventListener('visibilitychange', () => { if (document.visibilityState === 'visible') update(); });
}

function showOffline() {
  say(navigator.serviceWorker.controller ? `build ${BUILD} · works offline` : `build ${BUILD}`);
}

/**
 * Run `f` once the page's first answer is over (runs.js: shown, failed or waiting for the
 * visitor): installing fetches and hashes every file of the build, which on a small machine
 * would take the cores from the first run. A page that never gets there (the core could not
 * start) goes on 10 s after its load; a framed page computes nothing and does not wait.
 */
function afterFirstAnswer(f) {
  const root = document.documentElement;
  if (root.dataset.firstRun === 'over' || root.dataset.framed) { f(); return; }
  let done = false;
  const once = () => { if (!done) { done = true; f(); } };
  window.addEventListener('heelwave-first-run', once, { once: true });
  window.addEventListener('load', () => setTimeout(once, 10000), { once: true });
}

if (BUILD !== 'dev' && 'serviceWorker' in navigator && window.isSecureContext) {
  say(`build ${BUILD}`);
  afterFirstAnswer(() => start().catch((e) => say(`build ${BUILD} · not available offline (${e && e.message ? e.message : e})`)));
} else if (BUILD !== 'dev') {
  say(`build ${BUILD} · not available offline in this browser`);
}

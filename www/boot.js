// Start-up as early as the page allows (a classic script in <head>, run while the page's
// modules are still loading): the core's compile (WebAssembly.compileStreaming of the
// preloaded .wasm of the first module, pkg/first/) and the two workers of the statics and
// the first run, which load their script meanwhile. The page's modules (app.js through engine.js) take both over:
// window.heelwaveBoot = { compiled, workers: [{ worker, made, messages, error }] }; what a
// worker says before engine.js listens is kept in `messages`. A framed page (frame-guard.js)
// starts nothing. Without this script (or where it cannot start) engine.js does it all itself.
(function boot() {
  if (document.documentElement.dataset.framed) return;
  if (typeof WebAssembly !== 'object' || typeof Worker !== 'function') return;
  const url = new URL('pkg/first/heelwave_bg.wasm', document.baseURI);
  // null when streaming is not possible (a server without application/wasm): engine.js then
  // compiles from the bytes and reports errors.
  const compiled = WebAssembly.compileStreaming
    ? WebAssembly.compileStreaming(fetch(url)).catch(() => null) : Promise.resolve(null);
  const workers = [];
  for (let i = 0; i < 2; i++) {
    const entry = { worker: null, made: performance.timeOrigin + performance.now(), messages: [], error: null };
    try {
      entry.worker = new Worker(new URL('worker.js', document.baseURI), { type: 'module', name: 'heelwave core' });
    } catch (e) {
      break;
    }
    entry.worker.onmessage = (ev) => { entry.messages.push(ev.data); };
    entry.worker.onerror = (ev) => { ev.preventDefault(); entry.error = ev.message || 'could not start'; };
    workers.push(entry);
  }
  window.heelwaveBoot = { compiled, workers };
}());

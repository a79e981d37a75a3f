// The Tongue Viewer page: reads window.TONGUEPIPE_VIEWER_DATA (data.js, written by `tonguepipe viewer build`),
// builds the sliders, evaluates the networks or regressions on every move and redraws the surface.
// window.tongueViewer is the page's scripting interface (the browser tests use it).

import { Network, Linear, HullGauge, f64, u32, posture, displacementMagnitude, hullCheck, outsideBox, palateFaces, palateFootprint } from './model.js';
import { Renderer, cssGradient } from './render.js';
import * as files from './export.js';

const D = window.TONGUEPIPE_VIEWER_DATA;
const $ = (sel) => document.querySelector(sel);

function el(tag, attrs = {}, ...children) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (k === 'class') e.className = v;
    else if (k.startsWith('on')) e.addEventListener(k.slice(2), v);
    else e.setAttribute(k, v);
  }
  for (const c of children) e.append(c);
  return e;
}

const fmt = (v, d = 3) => (Math.abs(v) >= 1000 ? v.toFixed(0) : v.toFixed(d));

function start() {
  if (!D || D.format !== 'tonguepipe-viewer') {
    $('#status').textContent = 'No viewer data (data.js) found: build the site with `tonguepipe viewer build STUDY --out DIR`.';
    return;
  }
  const n = D.n_points;
  const k = D.parameters.length;
  const c = D.controls.length;
  const faces = u32(D.faces);
  const rest = f64(D.rest);
  const mean = f64(D.mean);
  const components = f64(D.components);
  const models = {
    network: { forward: new Network(D.forward), inverse: new Network(D.backward) },
    linear: { forward: new Linear(D.linear_forward), inverse: new Linear(D.linear_backward) },
  };
  const hullRows = D.hull.method === 'facets' ? f64(D.hull.rows) : null;
  // the sample (runs and rest) for the gauge by a small simplex where the facets are too many to ship
  const hullGauge = D.hull.sample ? new HullGauge(f64(D.hull.sample), k) : null;

  const state = {
    mode: 'forward',
    model: 'network',
    activations: new Float64Array(c),
    params: Float64Array.from(D.param_rest),
    positions: new Float64Array(3 * n),
    magnitude: new Float64Array(n),
    colour: new Float64Array(n),
    inside: null,
    hullText: '',
    rangeMs: 0,
    serve: null,
    fe: null,
    lastUpdateMs: 0,
    updates: 0,
    footprint: null,
    footprintArea: 0,
  };
  // the palate of a study whose model has one: drawn, and the posture's footprint on it on every move
  const palate = D.palate ? { points: f64(D.palate.points), faces: u32(D.palate.faces) } : null;
  const pf = palate ? palateFaces(palate.points, palate.faces) : null;
  if (pf) state.footprint = new Uint8Array(pf.n);

  // ------------------------------------------------------------------------------------------- sliders
  const actSliders = D.controls.map((name, i) => {
    const input = el('input', { type: 'range', min: '0', max: String(D.act_slider_max[i]), step: 'any', value: '0', 'data-control': name });
    if (!(D.act_slider_max[i] > 0)) input.disabled = true; // a control the study never activates
    const out = el('output', {}, '0.000');
    input.addEventListener('input', () => {
      state.activations[i] = Number(input.value);
      out.textContent = fmt(state.activations[i]);
      update();
    });
    $('#forward-sliders').append(el('label', { class: 'slider' }, el('span', { class: 'name' }, name), input, out));
    return { input, out };
  });
  const paramSliders = D.parameters.map((name, j) => {
    const input = el('input', { type: 'range', min: String(D.param_slider_min[j]), max: String(D.param_slider_max[j]), step: 'any', value: String(D.param_rest[j]), 'data-param': name });
    const out = el('output', {}, fmt(D.param_rest[j], 2));
    input.addEventListener('input', () => {
      state.params[j] = Number(input.value);
      out.textContent = fmt(state.params[j], 2);
      update();
    });
    $('#inverse-sliders').append(el('label', { class: 'slider' }, el('span', { class: 'name' }, name), input, out));
    return { input, out };
  });
  // read-outs: the predicted parameters (forward) and the activation bars (inverse)
  const paramCells = D.parameters.map((name) => {
    const v = el('span', { class: 'value', 'data-param-out': name }, '');
    $('#param-readout').append(el('span', { class: 'cell' }, el('span', { class: 'name' }, name), v));
    return v;
  });
  const barTop = Math.max(...D.act_slider_max);
  const bars = D.controls.map((name) => {
    const fill = el('span', { class: 'fill' });
    const v = el('span', { class: 'value', 'data-control-out': name }, '');
    $('#activation-bars').append(el('div', { class: 'bar' }, el('span', { class: 'name' }, name), el('span', { class: 'track' }, fill), v));
    return { fill, v };
  });

  // ------------------------------------------------------------------------------------------ drawing
  let renderer = null;
  try {
    renderer = new Renderer($('#canvas'), n, faces, rest);
  } catch (err) {
    $('#canvas').append(el('div', { class: 'nogl' }, `WebGL is not available here (${err.message}); the numbers still update.`));
  }
  if (palate) {
    document.body.classList.add('has-palate');
    if (renderer) renderer.addPalate(palate.points, palate.faces);
  }
  $('#colourbar .gradient').style.background = cssGradient();
  $('#colourbar .top').textContent = `${fmt(D.u_max, 1)} mm`;
  $('#colourbar .mid').textContent = `${fmt(D.u_max / 2, 1)}`;
  $('#fe-colourbar .gradient').style.background = cssGradient();

  function update() {
    const t0 = performance.now();
    const m = models[state.model];
    if (state.mode === 'forward') state.params = m.forward.predict(state.activations);
    else state.activations = m.inverse.predict(state.params);
    posture(mean, components, state.params, state.positions);
    displacementMagnitude(state.positions, rest, state.magnitude);
    for (let i = 0; i < n; i++) state.colour[i] = state.magnitude[i] / D.u_max;
    if (pf) {
      state.footprintArea = palateFootprint(pf, state.positions, D.palate.reach_mm, D.palate.touch_mm, state.footprint);
      $('#footprint').textContent = state.footprintArea > 0
        ? `touches the palate: footprint ${fmt(state.footprintArea, 1)} mm²` : 'clear of the palate';
    }
    if (renderer) {
      renderer.panels[0].update(state.positions, state.colour);
      if (pf) renderer.panels[0].setFootprint(state.footprint);
      renderer.requestRender();
    }
    readouts();
    rangeCheck();
    state.lastUpdateMs = performance.now() - t0;
    state.updates += 1;
  }

  function readouts() {
    state.params.forEach((p, j) => { paramCells[j].textContent = fmt(p, 2); });
    state.activations.forEach((a, i) => {
      bars[i].fill.style.width = `${Math.max(0, Math.min(1, a / barTop)) * 100}%`;
      bars[i].fill.classList.toggle('negative', a < 0);
      bars[i].v.textContent = fmt(a);
    });
  }

  // ------------------------------------------------------------------------------------- range check
  let hullRequest = 0;
  function rangeCheck() {
    const t0 = performance.now();
    rangeCheckNow();
    state.rangeMs = performance.now() - t0;
  }
  function rangeCheckNow() {
    const x = state.params;
    // parameters set by hand are tested against the hull with App. C's tolerance; a model's prediction
    // from activations with that model's (its largest a.x over the study's own runs and the rest)
    const how = state.mode === 'inverse' ? 'parameters' : state.model;
    const t = D.hull.tolerance[how];
    const lo = D.hull.box_min.map((v) => t * v);
    const hi = D.hull.box_max.map((v) => t * v);
    const box = outsideBox(lo, hi, x, D.box_tolerance);
    if (box.length) return showRange(false, `outside the sampled range: ${box.map((j) => D.parameters[j]).join(', ')} beyond the min/max box`);
    if (hullRows) {
      const h = hullCheck(hullRows, k, x, t);
      return showRange(h.inside, h.inside ? `inside the sampled range (hull of ${D.n_runs} runs and rest, ${D.hull.n_facets} facets, max a\u00b7x ${h.worst.toFixed(4)} \u2264 ${t.toFixed(4)})` : `outside the sampled range (beyond a hull facet: ${h.worst.toFixed(4)} > ${t.toFixed(4)})`);
    }
    if (hullGauge) {
      let g;
      try {
        g = hullGauge.gauge(x);
      } catch (err) {
        return showRange(null, `hull check failed: ${err.message}`);
      }
      const inside = g <= t;
      return showRange(inside, inside ? `inside the sampled range (hull of ${D.n_runs} runs and rest, gauge ${g.toFixed(4)} \u2264 ${t.toFixed(4)})` : `outside the sampled range (beyond the hull: gauge ${g.toFixed(4)} > ${t.toFixed(4)})`);
    }
    if (state.serve && state.serve.hull) {
      const id = ++hullRequest;
      showRange(null, 'checking the hull on the server ...');
      const body = { params: Array.from(x), model: how === 'parameters' ? null : how };
      fetch('api/hull', { method: 'POST', headers: { 'Content-Type': 'application/json' }, body: JSON.stringify(body) })
        .then((r) => r.json())
        .then((r) => {
          if (id !== hullRequest) return;
          if (r.error) return showRange(null, `hull check failed: ${r.error}`);
          showRange(r.inside, r.inside ? `inside the sampled range (hull of ${D.n_runs} runs and rest, gauge on the server)` : 'outside the sampled range (hull, gauge on the server)');
        })
        .catch((e) => showRange(null, `hull check failed: ${e}`));
      return;
    }
    return showRange(null, `inside the min/max box; the hull test (${D.hull.n_facets || 'too many'} facets) needs \`tonguepipe viewer serve\``);
  }

  function rangeMeaning() {
    const tol = D.hull.tolerance;
    const tx = (v) => (v === undefined ? 'LP' : v.toFixed(4));
    return `Range: the convex hull of the PCA parameters ${D.parameters[0]}\u2013${D.parameters[k - 1]} of the study's ${D.n_runs} runs and the rest posture, `
      + `as facets a\u00b7x \u2264 t (x in mm, centred on the runs' mean). t = ${tx(tol.parameters)} for parameters set by hand (inverse mode); `
      + `for a prediction from activations, the model's largest a\u00b7x on the study's own runs and the rest: network t = ${tx(tol.network)}, linear t = ${tx(tol.linear)}.`
      + (hullRows || !hullGauge ? '' : ` With ${D.hull.n_facets ? `${D.hull.n_facets} facets, too many for the page` : 'no facets'}, the page tests the same inequalities by the hull's gauge (the least t with x/t in the hull, max a\u00b7x), a small simplex on the ${D.hull.n_sample} points.`);
  }
  $('#range-meaning').textContent = rangeMeaning();

  function showRange(inside, text) {
    state.inside = inside;
    state.hullText = text;
    const flag = $('#range');
    flag.dataset.inside = inside === null ? 'unknown' : String(inside);
    flag.textContent = text;
  }

  // ---------------------------------------------------------------------------------- mode and model
  function setMode(mode) {
    state.mode = mode;
    document.body.dataset.mode = mode;
    $('#mode-forward').classList.toggle('active', mode === 'forward');
    $('#mode-inverse').classList.toggle('active', mode === 'inverse');
    if (mode === 'inverse') paramSliders.forEach((s, j) => { s.input.value = String(state.params[j]); s.out.textContent = fmt(state.params[j], 2); });
    else actSliders.forEach((s, i) => { const a = Math.max(0, state.activations[i]); s.input.value = String(a); state.activations[i] = Number(s.input.value); s.out.textContent = fmt(state.activations[i]); });
    update();
  }
  function setModel(model) {
    state.model = model;
    $('#model-network').classList.toggle('active', model === 'network');
    $('#model-linear').classList.toggle('active', model === 'linear');
    update();
  }
  $('#mode-forward').addEventListener('click', () => setMode('forward'));
  $('#mode-inverse').addEventListener('click', () => setMode('inverse'));
  $('#model-network').addEventListener('click', () => setModel('network'));
  $('#model-linear').addEventListener('click', () => setModel('linear'));

  function reset() {
    actSliders.forEach((s, i) => { s.input.value = '0'; state.activations[i] = 0; s.out.textContent = fmt(0); });
    paramSliders.forEach((s, j) => { s.input.value = String(D.param_rest[j]); state.params[j] = D.param_rest[j]; s.out.textContent = fmt(D.param_rest[j], 2); });
    update();
  }
  $('#reset').addEventListener('click', reset);

  /** Set sliders (as a user would: value then an input event). values: array or {name: value}. */
  function setSliders(kind, values) {
    const sliders = kind === 'activations' ? actSliders : paramSliders;
    const names = kind === 'activations' ? D.controls : D.parameters;
    sliders.forEach((s, i) => {
      const v = Array.isArray(values) || ArrayBuffer.isView(values) ? values[i] : values[names[i]];
      if (v === undefined) return;
      s.input.value = String(v);
      s.input.dispatchEvent(new Event('input'));
    });
  }

  // ----------------------------------------------------------------------------------------- views
  document.querySelectorAll('#views [data-view]').forEach((b) => b.addEventListener('click', () => renderer && renderer.view(b.dataset.view)));
  $('#ghost').addEventListener('change', (e) => renderer && renderer.setGhost(e.target.checked));
  $('#palate').addEventListener('change', (e) => renderer && renderer.setPalate(e.target.checked));

  // ---------------------------------------------------------------------------------------- exports
  const stem = () => `${D.study}-${state.mode}`;
  $('#export-stl').addEventListener('click', () => files.download(files.stl(state.positions, faces), `${stem()}.stl`));
  $('#export-ply').addEventListener('click', () => files.download(files.ply(state.positions, faces), `${stem()}.ply`));
  $('#export-vtu').addEventListener('click', () => files.download(files.vtu(state.positions, faces, rest), `${stem()}.vtu`));
  function sliderJSON() {
    return {
      format: 'tonguepipe-viewer-sliders',
      version: 1,
      study: D.study,
      basis: D.basis,
      mode: state.mode,
      model: state.model,
      activations: Object.fromEntries(D.controls.map((nm, i) => [nm, state.activations[i]])),
      parameters: Object.fromEntries(D.parameters.map((nm, j) => [nm, state.params[j]])),
      inside_hull: state.inside,
    };
  }
  $('#export-json').addEventListener('click', () => files.download(new Blob([JSON.stringify(sliderJSON(), null, 1)], { type: 'application/json' }), `${stem()}-sliders.json`));
  function loadJSON(obj) {
    if (obj.format !== 'tonguepipe-viewer-sliders') throw new Error('not a slider file of the Tongue Viewer');
    if (obj.model) setModel(obj.model);
    setMode(obj.mode === 'inverse' ? 'inverse' : 'forward');
    if (state.mode === 'inverse') setSliders('parameters', obj.parameters || {});
    else setSliders('activations', obj.activations || {});
  }
  $('#import-json').addEventListener('change', (e) => {
    const f = e.target.files[0];
    if (!f) return;
    f.text().then((t) => loadJSON(JSON.parse(t))).catch((err) => status(`cannot load ${f.name}: ${err.message}`));
    e.target.value = '';
  });

  function status(text) {
    $('#status').textContent = text;
  }

  // ------------------------------------------------------------------------- serve mode: solve this
  function solve() {
    const acts = Array.from(state.activations, (a) => Math.max(0, a));
    const predicted = state.positions.slice();
    const btn = $('#solve');
    btn.disabled = true;
    status(`solving with the bundled solver for ${D.controls.map((nm, i) => `${nm}=${acts[i].toFixed(3)}`).join(' ')} ...`);
    return fetch('api/solve', { method: 'POST', headers: { 'Content-Type': 'application/json' }, body: JSON.stringify({ activations: Object.fromEntries(D.controls.map((nm, i) => [nm, acts[i]])) }) })
      .then((r) => r.json())
      .then((r) => {
        if (r.error) throw new Error(r.error);
        showFE(Float64Array.from(r.positions), predicted, acts, r);
      })
      .catch((err) => status(`solve failed: ${err.message}`))
      .finally(() => { btn.disabled = false; });
  }

  function showFE(fePositions, predicted, acts, info) {
    const diff = new Float64Array(n);
    let max = 0;
    let sum2 = 0;
    for (let i = 0; i < n; i++) {
      const d = Math.hypot(fePositions[3 * i] - predicted[3 * i], fePositions[3 * i + 1] - predicted[3 * i + 1], fePositions[3 * i + 2] - predicted[3 * i + 2]);
      diff[i] = d;
      max = Math.max(max, d);
      sum2 += d * d;
    }
    const rms = Math.sqrt(sum2 / n);
    const scale = max > 0 ? max : 1;
    state.fe = { positions: fePositions, predicted, diff, max, rms, activations: acts, info };
    if (renderer) {
      renderer.second.update(fePositions, Array.from(diff, (d) => d / scale));
      if (pf) {
        const touched = new Uint8Array(pf.n);
        palateFootprint(pf, fePositions, D.palate.reach_mm, D.palate.touch_mm, touched);
        renderer.second.setFootprint(touched);
      }
      renderer.setSplit(true);
    }
    document.body.classList.add('split');
    $('#fe-colourbar .top').textContent = `${fmt(scale, 2)} mm`;
    $('#fe-colourbar .mid').textContent = `${fmt(scale / 2, 2)}`;
    const how = info.source === 'study' ? `run ${info.run_id} of the study` : `bundled solver, ${info.seconds.toFixed(1)} s${info.reused ? ', an earlier solve reused' : ''}`;
    $('#fe-info').textContent = `FE posture (${how}) beside the ${state.mode === 'forward' ? state.model : 'requested'} prediction: |FE − prediction| max ${fmt(max, 3)} mm, RMS ${fmt(rms, 3)} mm`;
    $('#fe-info').dataset.max = String(max);
    status('FE solve done');
  }
  $('#solve').addEventListener('click', solve);
  $('#close-fe').addEventListener('click', () => {
    state.fe = null;
    document.body.classList.remove('split');
    if (renderer) renderer.setSplit(false);
  });

  // ------------------------------------------------------------------------------------- study info
  $('#study').textContent = D.basis === D.study ? `${D.study}: ${D.n_runs} runs, ${n} surface nodes, ${k} parameters` : `${D.study} on the basis of ${D.basis}: ${D.n_runs} runs, ${n} surface nodes, ${k} parameters`;
  document.title = `Tongue Viewer: ${D.study}`;

  function detectServe() {
    if (!location.protocol.startsWith('http')) return Promise.resolve(null);
    return fetch('api/info')
      .then((r) => (r.ok ? r.json() : null))
      .then((info) => (info && info.mode === 'serve' ? info : null))
      .catch(() => null);
  }

  // ------------------------------------------------------------------------------- scripting interface
  /** Move a slider `moves` times and draw each time, synchronously: ms per move (compute + draw + GPU). */
  function benchmark(moves = 200, parts = 'all') {
    const times = [];
    const s = actSliders.length ? actSliders : paramSliders;
    const wasMode = state.mode;
    setMode(actSliders.length ? 'forward' : 'inverse');
    for (let i = 0; i < moves; i++) {
      const slider = s[i % s.length].input;
      const t0 = performance.now();
      if (parts !== 'draw') {
        slider.value = String(Number(slider.min) + ((i * 0.37) % 1) * (Number(slider.max) - Number(slider.min)));
        slider.dispatchEvent(new Event('input'));
      }
      if (renderer && parts !== 'compute') {
        renderer.render();
        renderer.finish();
      }
      times.push(performance.now() - t0);
    }
    setMode(wasMode);
    times.sort((a, b) => a - b);
    const q = (f) => times[Math.min(times.length - 1, Math.floor(f * times.length))];
    const canvas = renderer ? renderer.renderer.domElement : null;
    return {
      moves, parts, median: q(0.5), p95: q(0.95), max: times[times.length - 1], webgl: !!renderer, points: n, faces: faces.length / 3,
      software: renderer ? renderer.software : null, antialias: renderer ? renderer.antialias : null,
      canvas: canvas ? [canvas.width, canvas.height] : null,
    };
  }

  /** Drag-like: one slider move per animation frame for `frames` frames; ms between frames (60 Hz = 16.7). */
  function frameRate(frames = 120) {
    const s = actSliders;
    setMode('forward');
    return new Promise((resolve) => {
      const stamps = [];
      let i = 0;
      const step = (t) => {
        stamps.push(t);
        if (i === frames) {
          const d = stamps.slice(1).map((v, j) => v - stamps[j]).sort((a, b) => a - b);
          const q = (f) => d[Math.min(d.length - 1, Math.floor(f * d.length))];
          resolve({ frames, median: q(0.5), p95: q(0.95), max: d[d.length - 1], mean: (stamps[stamps.length - 1] - stamps[0]) / frames });
          return;
        }
        const slider = s[i % s.length].input;
        slider.value = String(((i * 0.37) % 1) * Number(slider.max));
        slider.dispatchEvent(new Event('input')); // re-evaluates now; the frame is drawn at the next tick
        i += 1;
        requestAnimationFrame(step);
      };
      requestAnimationFrame(step);
    });
  }

  /**
   * The hull's gauge of each parameter point (max a.x over the facets, or the simplex on the sample) with
   * the ms each took: how = 'facets', 'simplex' or 'auto' (what the flag uses). For tests and benchmarks.
   */
  function rangeGauge(points, how = 'auto') {
    const use = how === 'auto' ? (hullRows ? 'facets' : 'simplex') : how;
    if (use === 'facets' && !hullRows) throw new Error('this page has no hull facets');
    if (use === 'simplex' && !hullGauge) throw new Error('this page has no hull sample');
    const values = [];
    const ms = [];
    const iterations = [];
    for (const x of points) {
      const t0 = performance.now();
      values.push(use === 'facets' ? hullCheck(hullRows, k, x, 1.0).worst : hullGauge.gauge(x));
      ms.push(performance.now() - t0);
      iterations.push(use === 'facets' ? 0 : hullGauge.iterations);
    }
    return { how: use, values, ms, iterations };
  }

  window.tongueViewer = {
    rangeGauge,
    renderer, // the three.js side (render.js), for developers
    frameRate,
    data: D,
    state: () => ({
      mode: state.mode,
      model: state.model,
      activations: Array.from(state.activations),
      params: Array.from(state.params),
      positions: Array.from(state.positions),
      inside: state.inside,
      rangeText: state.hullText,
      rangeMeaning: $('#range-meaning').textContent,
      rangeMs: state.rangeMs,
      serve: !!state.serve,
      fe: state.fe && { max: state.fe.max, rms: state.fe.rms, positions: Array.from(state.fe.positions), source: state.fe.info.source, reused: !!state.fe.info.reused, seconds: state.fe.info.seconds, runId: state.fe.info.run_id },
      lastUpdateMs: state.lastUpdateMs,
      updates: state.updates,
      footprint: state.footprint && Array.from(state.footprint),
      footprintArea: state.footprintArea,
      webgl: !!renderer,
    }),
    gpuPositions: () => (renderer ? Array.from(renderer.panels[0].geometry.attributes.position.array) : null),
    setMode,
    setModel,
    setSliders,
    reset,
    view: (name) => renderer && renderer.view(name),
    solve,
    sliderJSON,
    loadJSON,
    benchmark,
    renderNow: () => { if (renderer) { renderer.render(); renderer.finish(); } },
    ready: false,
  };

  setMode('forward');
  detectServe().then((info) => {
    state.serve = info;
    document.body.classList.toggle('serve', !!info);
    if (info) rangeCheck();
    window.tongueViewer.ready = true;
    document.body.dataset.ready = 'true';
  });
}

start();

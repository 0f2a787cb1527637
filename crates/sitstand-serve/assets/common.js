// sitstand serve: what the three pages share — calling the API, formatting, the URL that holds
// a page's inputs, and the movement player (stick figure and contact-force curve).
'use strict';

const sitstand = (() => {
  const $ = (sel, root = document) => root.querySelector(sel);

  /** POST JSON to the API; resolves to the answer, rejects with the server's message. */
  async function post(path, body, signal) {
    let r;
    try {
      r = await fetch(path, {
        method: 'POST',
        headers: { 'Content-Type': 'application/json' },
        body: JSON.stringify(body),
        signal,
      });
    } catch (e) {
      if (e.name === 'AbortError') throw e;
      throw new Error('The sitstand server cannot be reached. Is `sitstand serve` still running?');
    }
    let data = null;
    try { data = await r.json(); } catch (_) { /* not JSON */ }
    if (!r.ok) {
      const msg = (data && data.error) || `the server answered ${r.status}`;
      const err = new Error(msg);
      err.status = r.status;
      err.argument = data && data.argument;
      err.retryAfter = Number(r.headers.get('Retry-After') || 0);
      throw err;
    }
    return data;
  }

  async function getJSON(path) {
    const r = await fetch(path);
    if (!r.ok) throw new Error(`${path}: ${r.status}`);
    return r.json();
  }

  const fmt = (v, digits = 1) => (v === null || v === undefined || Number.isNaN(v)) ? '—' : Number(v).toFixed(digits);

  /** Reads the form's named inputs into an object of numbers/strings (empty fields left out). */
  function formValues(form) {
    const out = {};
    for (const el of form.querySelectorAll('input[name], select[name]')) {
      if (el.type === 'checkbox') { if (el.checked) out[el.name] = true; continue; }
      if (el.value === '') continue;
      out[el.name] = el.type === 'number' || el.type === 'range' ? Number(el.value) : el.value;
    }
    return out;
  }

  /** Fills the form from the page's query string; returns whether anything was there. */
  function fillFromURL(form) {
    const q = new URLSearchParams(window.location.search);
    let any = false;
    for (const [k, v] of q) {
      const el = form.querySelector(`[name="${CSS.escape(k)}"]`);
      if (!el) continue;
      if (el.type === 'checkbox') el.checked = v === 'true' || v === '1';
      else el.value = v;
      el.dispatchEvent(new Event('input', { bubbles: true }));
      any = true;
    }
    return any;
  }

  /** The page's URL with the form's values (shareable, reloadable). */
  function writeURL(values) {
    const q = new URLSearchParams();
    for (const [k, v] of Object.entries(values)) q.set(k, String(v));
    const url = `${window.location.pathname}${q.toString() ? '?' + q : ''}`;
    window.history.replaceState(null, '', url);
    return new URL(url, window.location.href).href;
  }

  function showError(box, err) {
    box.hidden = false;
    box.textContent = err.message + (err.retryAfter ? ` (try again in ${err.retryAfter} s)` : '');
  }

  const SVG = 'http://www.w3.org/2000/svg';
  function el(name, attrs = {}, parent = null) {
    const e = document.createElementNS(SVG, name);
    for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
    if (parent) parent.appendChild(e);
    return e;
  }

  /**
   * A movement player in `root`: the stick figure (heel, toe, ankle, knee, hip, head per frame)
   * beside the contact-force curve with a cursor; play/pause and a frame slider (keyboard:
   * the slider's arrow keys step frames).
   */
  function player(root, movement, label) {
    root.innerHTML = '';
    if (!movement || !movement.sticks || movement.sticks.length === 0) {
      root.textContent = 'No movement to play.';
      return null;
    }
    const n = movement.sticks.length;
    // Stick figure box: every frame's points.
    let [x0, x1, y1] = [Infinity, -Infinity, -Infinity];
    for (const s of movement.sticks) for (const [x, y] of s) { x0 = Math.min(x0, x); x1 = Math.max(x1, x); y1 = Math.max(y1, y); }
    const pad = 0.08;
    const W = 260, H = 300;
    const scale = Math.min((W - 20) / (x1 - x0 + 2 * pad), (H - 20) / (y1 + pad));
    const px = (x) => 10 + (x - x0 + pad) * scale;
    const py = (y) => H - 10 - y * scale;
    const fig = el('svg', { viewBox: `0 0 ${W} ${H}`, role: 'img', 'aria-label': `${label}: stick figure` }, root);
    el('line', { x1: 0, x2: W, y1: py(0), y2: py(0), stroke: '#888', 'stroke-width': 1 }, fig);
    const foot = el('path', { fill: '#c9d3df', stroke: '#56657a', 'stroke-width': 1.5 }, fig);
    const leg = el('polyline', { fill: 'none', stroke: '#1f5fa8', 'stroke-width': 5, 'stroke-linecap': 'round', 'stroke-linejoin': 'round' }, fig);
    const trunk = el('line', { stroke: '#b3452c', 'stroke-width': 7, 'stroke-linecap': 'round' }, fig);
    const hip = el('circle', { r: 5, fill: '#fff', stroke: '#1d2430', 'stroke-width': 2 }, fig);

    // Force curve.
    const CW = 520, CH = 300, L = 56, R = 12, T = 14, B = 40;
    const t = movement.times_s, f = movement.hjcf_n;
    const tMax = t[n - 1] || 1;
    const fMax = Math.max(...f.filter(Number.isFinite), 1) * 1.1;
    const cx = (v) => L + (v / tMax) * (CW - L - R);
    const cy = (v) => CH - B - (v / fMax) * (CH - T - B);
    const curve = el('svg', { viewBox: `0 0 ${CW} ${CH}`, role: 'img', 'aria-label': `${label}: hip contact force over time` }, root);
    el('line', { x1: L, x2: CW - R, y1: cy(0), y2: cy(0), stroke: '#444' }, curve);
    el('line', { x1: L, x2: L, y1: T, y2: cy(0), stroke: '#444' }, curve);
    const step = Math.pow(10, Math.floor(Math.log10(fMax / 2)));
    const tick = fMax / step > 10 ? step * 2 : step;
    for (let v = 0; v <= fMax; v += tick) {
      el('line', { x1: L - 4, x2: L, y1: cy(v), y2: cy(v), stroke: '#444' }, curve);
      const tx = el('text', { x: L - 7, y: cy(v) + 4, 'text-anchor': 'end', 'font-size': 11 }, curve);
      tx.textContent = String(Math.round(v));
    }
    for (let s = 0; s <= tMax + 1e-9; s += 0.25) {
      const tx = el('text', { x: cx(s), y: CH - B + 16, 'text-anchor': 'middle', 'font-size': 11 }, curve);
      tx.textContent = s.toFixed(2);
    }
    const xl = el('text', { x: (L + CW) / 2, y: CH - 6, 'text-anchor': 'middle', 'font-size': 12 }, curve);
    xl.textContent = 'time after lift-off (s)';
    const yl = el('text', { x: 14, y: CH / 2, 'text-anchor': 'middle', 'font-size': 12, transform: `rotate(-90 14 ${CH / 2})` }, curve);
    yl.textContent = 'hip contact force (N, per hip)';
    const d = f.map((v, i) => `${i ? 'L' : 'M'}${cx(t[i]).toFixed(1)} ${cy(Number.isFinite(v) ? v : 0).toFixed(1)}`).join(' ');
    el('path', { d, fill: 'none', stroke: '#b3452c', 'stroke-width': 2, class: 'curve' }, curve);
    const cursor = el('line', { y1: T, y2: cy(0), stroke: '#1f5fa8', 'stroke-width': 1.5, 'stroke-dasharray': '4 3' }, curve);
    const dot = el('circle', { r: 4, fill: '#1f5fa8' }, curve);

    const controls = document.createElement('div');
    controls.className = 'controls';
    const btn = document.createElement('button');
    btn.type = 'button';
    btn.className = 'secondary';
    btn.textContent = 'Play';
    const slider = document.createElement('input');
    slider.type = 'range'; slider.min = 0; slider.max = n - 1; slider.value = 0;
    slider.setAttribute('aria-label', `${label}: frame`);
    const readout = document.createElement('span');
    readout.className = 'muted';
    readout.setAttribute('aria-live', 'off');
    controls.append(btn, slider, readout);
    root.appendChild(controls);

    function show(i) {
      const s = movement.sticks[i];
      const [heel, toe, ankle, knee, hipP, head] = s;
      foot.setAttribute('d', `M${px(heel[0])} ${py(heel[1])} L${px(toe[0])} ${py(toe[1])} L${px(ankle[0])} ${py(ankle[1])} Z`);
      leg.setAttribute('points', [ankle, knee, hipP].map(([x, y]) => `${px(x)},${py(y)}`).join(' '));
      trunk.setAttribute('x1', px(hipP[0])); trunk.setAttribute('y1', py(hipP[1]));
      trunk.setAttribute('x2', px(head[0])); trunk.setAttribute('y2', py(head[1]));
      hip.setAttribute('cx', px(hipP[0])); hip.setAttribute('cy', py(hipP[1]));
      cursor.setAttribute('x1', cx(t[i])); cursor.setAttribute('x2', cx(t[i]));
      dot.setAttribute('cx', cx(t[i])); dot.setAttribute('cy', cy(Number.isFinite(f[i]) ? f[i] : 0));
      slider.value = i;
      root.dataset.frame = String(i);
      readout.textContent = `t = ${t[i].toFixed(2)} s, ${Math.round(f[i])} N`;
    }
    let timer = null;
    function stop() { if (timer) { clearInterval(timer); timer = null; } btn.textContent = 'Play'; }
    btn.addEventListener('click', () => {
      if (timer) { stop(); return; }
      let i = Number(slider.value) >= n - 1 ? 0 : Number(slider.value);
      btn.textContent = 'Pause';
      const dt = Math.max(10, (tMax / n) * 1000);
      timer = setInterval(() => { show(i); i += 1; if (i >= n) { stop(); } }, dt);
    });
    slider.addEventListener('input', () => { stop(); show(Number(slider.value)); });
    show(0);
    return { show, frames: n };
  }

  /** Puts an SVG document (the report crate's figure) into `box`. */
  function figure(box, svgText, caption) {
    box.innerHTML = svgText || '<p class="muted">No figure.</p>';
    if (caption) box.setAttribute('aria-label', caption);
  }

  return { $, post, getJSON, fmt, formValues, fillFromURL, writeURL, showError, player, figure };
})();

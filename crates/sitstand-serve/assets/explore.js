// The explore page: every change of a condition → POST /api/study (debounced; an older request
// is aborted) → Figs 5a–d (the report crate's SVG) and the comparison with the paper.
'use strict';

(() => {
  const { $, post, getJSON, fmt, formValues, fillFromURL, writeURL, showError, figure } = sitstand;
  const form = $('#explore-form');
  const STRENGTH = ['hip_extensors', 'knee_extensors', 'plantarflexors'];
  const DEFAULTS = {};
  for (const el of form.querySelectorAll('input[name], select[name]')) DEFAULTS[el.name] = el.value;
  const FIGS = [
    ['fig5a_hjcf_vs_seat_off_hip', '5a contact force vs hip flexion'],
    ['fig5b_hjcf_vs_hip_moment', '5b contact force vs hip moment'],
    ['fig5c_extensor_force_vs_seat_off_hip', '5c extensor force'],
    ['fig5d_hip_moment_vs_seat_off_hip', '5d hip moment'],
  ];
  // Each preset's force–length width (/api/defaults): the slider's value under it, sent only when
  // moved away from it (a width given overrides the preset's, as in a configuration file).
  const PRESET_WIDTH = { '': DEFAULTS.force_length_width };
  const presetWidth = () => String(PRESET_WIDTH[$('#preset').value] ?? PRESET_WIDTH['']);
  function followPreset() {
    DEFAULTS.force_length_width = presetWidth();
    $('#force_length_width').value = DEFAULTS.force_length_width;
  }
  let shown = FIGS[0][0];
  let answer = null;
  let inflight = null;
  let timer = null;
  let generation = 0;

  const tabs = $('#tabs');
  for (const [name, label] of FIGS) {
    const b = document.createElement('button');
    b.type = 'button'; b.role = 'tab'; b.textContent = `Fig. ${label}`;
    b.dataset.fig = name;
    b.setAttribute('aria-selected', String(name === shown));
    b.addEventListener('click', () => { shown = name; drawFigure(); });
    tabs.appendChild(b);
  }

  function showOutputs() {
    for (const el of form.querySelectorAll('input[type=range]')) {
      const out = $(`#${el.id}-out`);
      if (out) out.textContent = el.value;
    }
  }

  /** Only what differs from the paper's conditions goes into the request and the URL. */
  function changed() {
    const v = formValues(form);
    const out = {};
    for (const [k, x] of Object.entries(v)) if (String(x) !== String(DEFAULTS[k])) out[k] = x;
    return out;
  }

  function request(values) {
    const body = {};
    const strength = {};
    for (const [k, v] of Object.entries(values)) {
      if (STRENGTH.includes(k)) strength[k] = v; else body[k] = v;
    }
    if (Object.keys(strength).length) body.strength = strength;
    return body;
  }

  function drawFigure() {
    for (const b of tabs.children) b.setAttribute('aria-selected', String(b.dataset.fig === shown));
    if (answer) figure($('#fig5'), answer.figures[shown], shown);
  }

  function drawTable() {
    const rows = answer.comparison;
    const cols = [];
    for (const r of rows) for (const s of r.sitstand) if (!cols.includes(s.column)) cols.push(s.column);
    const name = (c) => c === 'all' ? 'sitstand' : c === 'activation_squared' ? 'sitstand J1' : c === 'stress_squared' ? 'sitstand J2' : c;
    $('#comparison thead').innerHTML = '';
    const hr = document.createElement('tr');
    for (const h of ['Quantity', 'Source', 'Paper', ...cols.map(name)]) {
      const th = document.createElement('th'); th.textContent = h; hr.appendChild(th);
    }
    $('#comparison thead').appendChild(hr);
    const tb = $('#comparison tbody');
    tb.innerHTML = '';
    for (const r of rows) {
      const tr = document.createElement('tr');
      tr.dataset.key = r.key;
      const td = (text, cls) => { const c = document.createElement('td'); c.textContent = text; if (cls) c.className = cls; tr.appendChild(c); return c; };
      td(`${r.label}${r.unit ? ' (' + r.unit + ')' : ''}`);
      td(r.paper_source);
      const digits = Math.abs(r.paper) >= 100 ? 0 : 2;
      td(`${fmt(r.paper, digits)}${r.paper_sd !== null ? ' ± ' + fmt(r.paper_sd, digits) : ''}`, 'num paper');
      for (const c of cols) {
        const s = r.sitstand.find((x) => x.column === c);
        const cell = td('', 'num');
        if (s && s.value !== null) {
          cell.dataset.value = String(s.value);
          cell.textContent = `${fmt(s.value, digits)}${s.sd !== null ? ' ± ' + fmt(s.sd, digits) : ''} `;
          const d = document.createElement('span'); d.className = 'diff muted';
          d.textContent = s.difference !== null ? `(${s.difference >= 0 ? '+' : ''}${fmt(s.difference, digits)})` : '';
          cell.appendChild(d);
        } else cell.textContent = '—';
      }
      tb.appendChild(tr);
    }
  }

  async function recompute() {
    const values = changed();
    writeURL(values);
    $('#error').hidden = true;
    if (inflight) inflight.abort();
    const ctl = new AbortController();
    inflight = ctl;
    const mine = ++generation;
    $('#results').dataset.ready = 'false';
    $('#status').textContent = 'Recomputing the study…';
    const t0 = performance.now();
    try {
      const a = await post('/api/study', request(values), ctl.signal);
      if (mine !== generation) return;
      answer = a;
      drawFigure();
      drawTable();
      const s = a.summary;
      // The model, as the CLI prints it; the calibrated preset's results are labelled (here and
      // in each figure), the literature default is named.
      const label = $('#model-label');
      label.textContent = s.provenance.model;
      label.dataset.preset = s.provenance.preset;
      label.classList.toggle('calibrated', s.provenance.preset === 'paper-calibrated');
      const objs = Object.entries(s.objectives).map(([k, o]) => `${k === 'activation_squared' ? 'J1' : 'J2'}: ${o.movements_feasible} solvable`).join(', ');
      $('#counts').textContent = `${s.postures_generated} seat-off postures, ${s.movements_adopted} movements adopted, ${s.movements_normal} normal; ${objs}.`;
      $('#status').textContent = `Recomputed in ${Math.round(performance.now() - t0)} ms.`;
      $('#results').dataset.ready = 'true';
      $('#results').dataset.generation = String(mine);
    } catch (e) {
      if (e.name === 'AbortError') return;
      $('#status').textContent = '';
      showError($('#error'), e);
      $('#results').dataset.ready = 'error';
    } finally {
      if (inflight === ctl) inflight = null;
    }
  }

  function schedule() {
    showOutputs();
    clearTimeout(timer);
    timer = setTimeout(recompute, 250);
  }
  // A preset chosen by the user moves the width slider to the preset's width (filling the form
  // from the URL dispatches only `input`, so a shared width is kept).
  $('#preset').addEventListener('change', followPreset);
  form.addEventListener('input', schedule);
  form.addEventListener('change', schedule);
  form.addEventListener('submit', (e) => { e.preventDefault(); recompute(); });
  $('#reset').addEventListener('click', () => {
    $('#preset').value = '';
    DEFAULTS.force_length_width = PRESET_WIDTH[''];
    for (const el of form.querySelectorAll('input[name], select[name]')) el.value = DEFAULTS[el.name];
    schedule();
  });
  window.sitstandExplore = { answer: () => answer };
  (async () => {
    try {
      for (const p of (await getJSON('/api/defaults')).presets) {
        PRESET_WIDTH[p.preset === 'literature' ? '' : p.preset] = String(p.force_length_width);
      }
    } catch (_) { /* the literature width only: the page still works */ }
    const given = new URLSearchParams(window.location.search);
    fillFromURL(form);
    DEFAULTS.force_length_width = presetWidth();
    if (!given.has('force_length_width')) $('#force_length_width').value = DEFAULTS.force_length_width;
    showOutputs();
    clearTimeout(timer);
    recompute();
  })();
})();

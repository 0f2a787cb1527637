// The advice page: the form → POST /api/advice → the answer cards, the summary in words, the
// movement played, the figures, the printable sheet. The URL holds the inputs.
'use strict';

(() => {
  const { $, post, fmt, formValues, fillFromURL, writeURL, showError, player, figure } = sitstand;
  const form = $('#advice-form');
  const STRENGTH = ['hip_extensors', 'knee_extensors', 'plantarflexors'];
  let inflight = null;
  let last = null;

  /** The API request of the form (strength fields gathered into one map). */
  function request(values) {
    const body = {};
    const strength = {};
    for (const [k, v] of Object.entries(values)) {
      if (STRENGTH.includes(k)) strength[k] = v;
      else body[k] = v;
    }
    if (Object.keys(strength).length) body.strength = strength;
    return body;
  }

  function limitText(a) {
    // What the library says binds the advice (issue 13's field, when present), else what it says
    // when nothing qualifies, else the summary's own lines.
    if (a.binding && typeof a.binding === 'object' && a.binding.text) return a.binding.text;
    if (typeof a.binding === 'string') return a.binding;
    if (a.binding_constraint) return typeof a.binding_constraint === 'string' ? a.binding_constraint : (a.binding_constraint.text || JSON.stringify(a.binding_constraint));
    if (a.explanation) return a.explanation.text || a.explanation.summary || 'No movement qualifies: see below.';
    return 'The model admits this movement within every limit given; see the lines below for how it compares with a typical movement.';
  }

  function render(answer, values) {
    last = answer;
    const a = answer.advice;
    const m = a.movement;
    const weight = (a.effective.mass_kg * 9.8);
    $('#feet-ankle-cm').textContent = m ? fmt(m.ankle_in_front_of_hip_cm, 1) : '—';
    $('#feet-heel-cm').textContent = m ? fmt(m.heel_in_front_of_hip_cm, 1) : '—';
    $('#lean-deg').textContent = m ? fmt(m.trunk_deg, 1) : '—';
    $('#hip-deg').textContent = m ? fmt(m.seat_off_hip_deg, 1) : '—';
    $('#peak-n').textContent = m && m.peak_hjcf_n !== null ? fmt(m.peak_hjcf_n, 0) : '—';
    $('#peak-bw').textContent = m && m.peak_hjcf_body_weights !== null ? fmt(m.peak_hjcf_body_weights, 2) : '—';
    const iv = m && m.interval;
    const ivText = iv && iv.peak_hjcf_n
      ? `; interval ${fmt(iv.peak_hjcf_n.p05, 0)}–${fmt(iv.peak_hjcf_n.p95, 0)} N (5–95 % over ${iv.trials} model variants, ${iv.feasible_trials} solvable)`
      : (iv ? `; solvable in ${iv.feasible_trials} of ${iv.trials} model variants` : '');
    $('#interval-text').textContent = ivText;
    const ivEl = $('#interval-text');
    ivEl.dataset.p05 = iv && iv.peak_hjcf_n ? String(iv.peak_hjcf_n.p05) : '';
    ivEl.dataset.p95 = iv && iv.peak_hjcf_n ? String(iv.peak_hjcf_n.p95) : '';
    $('#limit-text').textContent = limitText(a);
    const ul = $('#summary');
    ul.innerHTML = '';
    for (const line of a.summary) {
      const li = document.createElement('li');
      li.textContent = line;
      ul.appendChild(li);
    }
    const ex = $('#explanation');
    if (a.explanation) {
      ex.hidden = false;
      ex.textContent = a.summary.filter((l) => /qualif|rule|relax/i.test(l)).join(' ') || 'No movement qualifies.';
    } else {
      ex.hidden = true;
    }
    player($('#player'), answer.advised, 'The advised movement');
    figure($('#fig-posture'), answer.figures.advice_posture, 'The advised seat-off posture beside a typical one');
    figure($('#fig-movement'), answer.figures.advice_movement, 'The advised movement, frame by frame, with its forces');
    $('#command').textContent = answer.command;
    // The model the advice was computed with, as the CLI prints it; the calibrated preset's
    // results carry its label here, on the sheet and in the figures (as in the CLI's files).
    const calibrated = a.preset === 'paper-calibrated';
    const label = $('#model-label');
    label.textContent = a.model;
    label.classList.toggle('calibrated', calibrated);
    label.dataset.preset = a.preset;
    $('#sheet-model').hidden = !calibrated;
    $('#sheet-model').textContent = calibrated ? a.model : '';
    // The patient's sheet.
    const e = a.effective;
    $('#sheet-for').textContent = `For a person of ${fmt(e.height_m, 2)} m and ${fmt(e.mass_kg, 1)} kg, on a seat ${fmt(e.seat_height_m, 2)} m high.`;
    $('#sheet-feet').textContent = m
      ? `Sit near the front of the seat. Put your feet so that your heels are about ${fmt(Math.abs(m.heel_in_front_of_hip_cm), 0)} cm ${m.heel_in_front_of_hip_cm >= 0 ? 'in front of' : 'behind'} the seat's front edge (ankles ${fmt(m.ankle_in_front_of_hip_cm, 0)} cm in front of it).`
      : 'No movement fits all the limits given: ask your clinician.';
    $('#sheet-lean').textContent = m ? `Lean your upper body about ${fmt(m.trunk_deg, 0)}° forward from upright as you lift off the seat.` : '';
    $('#sheet-rise').textContent = m ? `Then rise smoothly to standing in about ${fmt(e.movement_duration_s, 1)} seconds.` : '';
    $('#sheet-force').textContent = m && m.peak_hjcf_n !== null
      ? `Expected peak force on each hip: about ${fmt(m.peak_hjcf_body_weights, 1)} times your body weight.`
      : '';
    figure($('#sheet-figure'), answer.figures.advice_posture, '');
    $('#sheet-date').textContent = new Date().toISOString().slice(0, 10);
    document.title = m
      ? `sitstand — feet ${fmt(m.ankle_in_front_of_hip_cm, 1)} cm, lean ${fmt(m.trunk_deg, 1)}°`
      : 'sitstand — no movement qualifies';
    $('#results').dataset.ready = 'true';
    void weight;
  }

  async function advise() {
    const values = formValues(form);
    writeURL(values);
    for (const el of form.querySelectorAll('input')) el.removeAttribute('aria-invalid');
    $('#error').hidden = true;
    if (inflight) inflight.abort();
    const ctl = new AbortController();
    inflight = ctl;
    $('#results').setAttribute('aria-busy', 'true');
    $('#results').dataset.ready = 'false';
    $('#status').textContent = 'Searching the movements…';
    $('#advise').disabled = true;
    const t0 = performance.now();
    try {
      const answer = await post('/api/advice', request(values), ctl.signal);
      render(answer, values);
      $('#status').textContent = `Answered in ${Math.round(performance.now() - t0)} ms.`;
    } catch (e) {
      if (e.name === 'AbortError') return;
      $('#status').textContent = '';
      showError($('#error'), e);
      const field = e.argument && (form.querySelector(`[name="${e.argument}"]`) || form.querySelector(`[name="${String(e.argument).replace(/^strength\.?/, '')}"]`));
      // A configuration key names its field too (body.height_m → height_m).
      const key = /'([a-z_.]+)'/.exec(e.message);
      const byKey = key && form.querySelector(`[name="${key[1].split('.').pop()}"]`);
      const target = field || byKey;
      if (target) { target.setAttribute('aria-invalid', 'true'); target.setAttribute('aria-describedby', 'error'); }
      $('#results').dataset.ready = 'error';
    } finally {
      if (inflight === ctl) { inflight = null; $('#advise').disabled = false; $('#results').setAttribute('aria-busy', 'false'); }
    }
  }

  form.addEventListener('submit', (ev) => { ev.preventDefault(); advise(); });
  $('#reset').addEventListener('click', () => {
    for (const el of form.querySelectorAll('input')) el.value = el.name === 'trials' ? '10' : '';
    $('#objective').value = 'activation_squared';
    $('#preset').value = '';
    advise();
  });
  $('#print').addEventListener('click', () => window.print());
  $('#copy-link').addEventListener('click', async () => {
    const url = window.location.href;
    try { await navigator.clipboard.writeText(url); $('#status').textContent = 'Link copied.'; }
    catch (_) { $('#status').textContent = `Link: ${url}`; }
  });
  fillFromURL(form);
  advise();
  window.sitstandAdvice = { last: () => last };
})();

// The recording page's video path: a side-view video chosen here is read in this page only (a
// blob: URL, so it can be seeked), its pose estimated frame by frame with MediaPipe's BlazePose
// (@mediapipe/pose, served by this server from /pose/), each frame's skeleton drawn over the
// video with a scrubber, and the keypoints (docs/video.md, "sitstand keypoints, JSON") sent to
// POST /api/keypoints; the answer is shown by recording.js's view. "Download keypoints" writes
// the CSV form of the same keypoints.
'use strict';

(() => {
  const { $, post, showError } = sitstand;
  const form = $('#video-form');
  if (!form) return;

  /** Longest video, s, and largest file, bytes (the page's limits; docs/video.md). */
  const MAX_DURATION_S = 120;
  const MAX_BYTES = 500 * 1024 * 1024;
  /** Fewest frames with a pose, as a share of the frames, for the keypoints to be sent. */
  const MIN_POSE_SHARE = 0.5;
  /** A frame whose better side's six points average a visibility below this is marked. */
  const LOW_VISIBILITY = 0.5;

  // BlazePose's 33 landmarks in its order (docs/video.md), the names of the CSV's columns.
  const NAMES = ['nose', 'left_eye_inner', 'left_eye', 'left_eye_outer', 'right_eye_inner', 'right_eye',
    'right_eye_outer', 'left_ear', 'right_ear', 'mouth_left', 'mouth_right', 'left_shoulder',
    'right_shoulder', 'left_elbow', 'right_elbow', 'left_wrist', 'right_wrist', 'left_pinky',
    'right_pinky', 'left_index', 'right_index', 'left_thumb', 'right_thumb', 'left_hip',
    'right_hip', 'left_knee', 'right_knee', 'left_ankle', 'right_ankle', 'left_heel',
    'right_heel', 'left_foot_index', 'right_foot_index'];
  // The six points of each side the planar model reads: shoulder, hip, knee, ankle, heel, toe.
  const SIDE = { left: [11, 23, 25, 27, 29, 31], right: [12, 24, 26, 28, 30, 32] };
  // The skeleton's lines (the legs and trunk drawn thicker: what the analysis uses).
  const BONES = [[11, 12], [11, 13], [13, 15], [12, 14], [14, 16], [11, 23], [12, 24], [23, 24],
    [23, 25], [25, 27], [27, 29], [29, 31], [27, 31], [24, 26], [26, 28], [28, 30], [30, 32], [28, 32],
    [0, 11], [0, 12]];
  const THICK = new Set(['11,23', '23,25', '25,27', '27,29', '29,31', '27,31', '12,24', '24,26', '26,28', '28,30', '30,32', '28,32']);

  const video = $('#pose-video');
  const canvas = $('#pose-canvas');
  const strip = $('#pose-strip');
  const scrub = $('#pose-scrub');
  const status = $('#pose-status');
  const progress = $('#pose-progress');
  const errorBox = $('#video-error');

  let available = null; // the server's pose files: { version } or null
  let poseReady = null; // Promise of the Pose instance
  let poseModel = null;
  let lastResults = null;
  let series = null; // the keypoints (JSON form)
  let stats = null;
  let stopRequested = false;
  let blobURL = null;
  let stampBase = 0; // ms: the first frame's timestamp of the video being estimated
  let stampLast = -1000; // ms: the last timestamp sent
  let videoName = null;

  fetch('/api/defaults').then((r) => r.json()).then((d) => {
    available = d.pose && d.pose.available ? d.pose : null;
    if (!available) {
      $('#video').disabled = true;
      $('#analyse-video').disabled = true;
      status.textContent = 'This server has no pose estimator: run scripts/pose-assets.sh and start sitstand serve with --pose-assets DIR (docs/video.md). Motion and keypoint files work without it.';
    }
  }).catch(() => {});

  /** Loads /pose/pose.js once (only when a video is analysed: pages without videos load nothing). */
  function loadScript() {
    if (window.Pose) return Promise.resolve();
    return new Promise((resolve, reject) => {
      const s = document.createElement('script');
      s.src = '/pose/pose.js';
      s.onload = () => resolve();
      s.onerror = () => reject(new Error('The pose estimator (/pose/pose.js) cannot be loaded from this server: run scripts/pose-assets.sh (docs/video.md).'));
      document.head.appendChild(s);
    });
  }

  /**
   * Whether the model's inference runs faster on the processor here: when the browser's WebGL
   * is a software renderer (SwiftShader, llvmpipe: no graphics card), whose inference is slower
   * than WebAssembly's (BENCHMARKS.md).
   */
  function softwareGraphics() {
    try {
      const gl = document.createElement('canvas').getContext('webgl2');
      if (!gl) return true;
      const info = gl.getExtension('WEBGL_debug_renderer_info');
      const renderer = String(info ? gl.getParameter(info.UNMASKED_RENDERER_WEBGL) : gl.getParameter(gl.RENDERER));
      return /swiftshader|llvmpipe|softpipe|software/i.test(renderer);
    } catch (_) {
      return false;
    }
  }

  async function getPose(model, cpu) {
    const key = `${model} ${cpu}`;
    if (poseReady && poseModel === key) return poseReady;
    if (poseReady) { const old = await poseReady.catch(() => null); if (old) await old.close().catch(() => {}); }
    poseModel = key;
    poseReady = (async () => {
      await loadScript();
      // eslint-disable-next-line no-undef
      const pose = new Pose({ locateFile: (file) => `/pose/${file}` });
      pose.setOptions({
        modelComplexity: model,
        smoothLandmarks: true,
        enableSegmentation: false,
        minDetectionConfidence: 0.5,
        minTrackingConfidence: 0.5,
        // The landmark model's inference on the processor (TFLite in WebAssembly) or on WebGL;
        // the image steps stay on WebGL either way.
        useCpuInference: cpu,
      });
      pose.onResults((r) => { lastResults = r; });
      await pose.initialize();
      return pose;
    })();
    poseReady.catch(() => { poseReady = null; });
    return poseReady;
  }

  function once(target, event, timeoutMs, what) {
    return new Promise((resolve, reject) => {
      const timer = setTimeout(() => { cleanup(); reject(new Error(what)); }, timeoutMs);
      const ok = () => { cleanup(); resolve(); };
      const bad = () => { cleanup(); reject(new Error(what)); };
      function cleanup() { clearTimeout(timer); target.removeEventListener(event, ok); target.removeEventListener('error', bad); }
      target.addEventListener(event, ok, { once: true });
      target.addEventListener('error', bad, { once: true });
    });
  }

  async function seek(t) {
    if (Math.abs(video.currentTime - t) < 1e-6 && video.readyState >= 2) return;
    const done = once(video, 'seeked', 30000, `The video cannot be seeked to ${t.toFixed(2)} s.`);
    video.currentTime = t;
    await done;
  }

  const round = (v, d) => { const k = 10 ** d; return Math.round(v * k) / k; };

  /** A frame's mean visibility over the better side's six points (0 without a pose). */
  function frameVisibility(points) {
    let best = 0;
    for (const idx of Object.values(SIDE)) {
      let s = 0;
      for (const i of idx) s += points[i] ? points[i][2] : 0;
      best = Math.max(best, s / idx.length);
    }
    return best;
  }

  function draw(i) {
    const ctx = canvas.getContext('2d');
    ctx.clearRect(0, 0, canvas.width, canvas.height);
    const f = series && series.frames[i];
    const label = $('#pose-frame');
    if (!f) { label.textContent = ''; return; }
    const q = stats.quality[i];
    label.textContent = `frame ${i + 1} of ${series.frames.length}, t = ${f.time_s.toFixed(2)} s${q === 'none' ? ': no person found' : q === 'low' ? ': low visibility' : ''}`;
    scrub.dataset.quality = q;
    const p = f.points;
    if (q === 'none') {
      ctx.fillStyle = 'rgba(179,69,44,0.25)';
      ctx.fillRect(0, 0, canvas.width, canvas.height);
      return;
    }
    const w = Math.max(2, canvas.width / 180);
    for (const [a, b] of BONES) {
      if (!p[a] || !p[b]) continue;
      const vis = Math.min(p[a][2], p[b][2]);
      ctx.strokeStyle = vis < LOW_VISIBILITY ? 'rgba(240,165,0,0.9)' : 'rgba(31,95,168,0.95)';
      ctx.lineWidth = THICK.has(`${a},${b}`) ? 2 * w : w;
      ctx.lineCap = 'round';
      ctx.beginPath(); ctx.moveTo(p[a][0], p[a][1]); ctx.lineTo(p[b][0], p[b][1]); ctx.stroke();
    }
    for (const pt of p) {
      if (!pt) continue;
      ctx.fillStyle = pt[2] < LOW_VISIBILITY ? '#f0a500' : '#fff';
      ctx.beginPath(); ctx.arc(pt[0], pt[1], 1.5 * w, 0, 2 * Math.PI); ctx.fill();
    }
    if (q === 'low') {
      ctx.strokeStyle = 'rgba(240,165,0,0.9)';
      ctx.lineWidth = 3 * w;
      ctx.strokeRect(0, 0, canvas.width, canvas.height);
    }
  }

  function drawStrip(upTo) {
    const n = series ? series.frames.length : 0;
    strip.width = Math.max(1, strip.clientWidth || 600);
    const ctx = strip.getContext('2d');
    ctx.clearRect(0, 0, strip.width, strip.height);
    for (let i = 0; i < Math.min(n, upTo); i++) {
      const q = stats.quality[i];
      ctx.fillStyle = q === 'ok' ? '#1f5fa8' : q === 'low' ? '#f0a500' : '#b3452c';
      const x0 = Math.floor((i / n) * strip.width);
      const x1 = Math.ceil(((i + 1) / n) * strip.width);
      ctx.fillRect(x0, 0, Math.max(1, x1 - x0), strip.height);
    }
  }

  /** Where frame `time` (s) is seeked to: the middle of its interval [i/rate, (i+1)/rate). */
  function seekTime(time) {
    return Math.min(video.duration - 1e-3, time + 0.5 / stats.rate_hz);
  }

  async function showFrame(i) {
    if (!series || !series.frames[i]) return;
    await seek(seekTime(series.frames[i].time_s));
    draw(i);
    form.dataset.frame = String(i);
  }

  // Frames are shown in order; a newer request replaces one waiting.
  let showing = Promise.resolve();
  scrub.addEventListener('input', () => {
    const i = Number(scrub.value);
    showing = showing.then(() => (Number(scrub.value) === i ? showFrame(i) : null)).catch(() => {});
  });

  /** The CSV form (docs/video.md, "sitstand keypoints, CSV"). */
  function toCSV(s) {
    const lines = [`# sitstand keypoints v1; model ${s.model}; image ${s.image_width_px}x${s.image_height_px} px; from ${videoName}`];
    lines.push(['time_s', ...NAMES.flatMap((n) => [`${n}_x_px`, `${n}_y_px`, `${n}_visibility`])].join(','));
    for (const f of s.frames) {
      const cells = [f.time_s.toFixed(4)];
      for (const p of f.points) {
        if (p) cells.push(p[0].toFixed(1), p[1].toFixed(1), p[2].toFixed(3));
        else cells.push('', '', '');
      }
      lines.push(cells.join(','));
    }
    return lines.join('\n') + '\n';
  }

  $('#download-keypoints').addEventListener('click', () => {
    if (!series) return;
    const blob = new Blob([toCSV(series)], { type: 'text/csv' });
    const a = document.createElement('a');
    a.href = URL.createObjectURL(blob);
    a.download = `${(videoName || 'video').replace(/\.[^.]*$/, '')}_keypoints.csv`;
    document.body.appendChild(a);
    a.click();
    a.remove();
    setTimeout(() => URL.revokeObjectURL(a.href), 10000);
  });

  $('#stop-video').addEventListener('click', () => { stopRequested = true; });

  function fail(message) {
    throw Object.assign(new Error(message), { fromPage: true });
  }

  async function estimate(file, rate, model, cpu) {
    if (file.size > MAX_BYTES) fail(`${file.name} is ${(file.size / 1048576).toFixed(0)} MB; the page takes videos of at most 500 MB (at most 2 minutes): cut the video to the rises.`);
    if (blobURL) URL.revokeObjectURL(blobURL);
    blobURL = URL.createObjectURL(file);
    videoName = file.name;
    const loaded = once(video, 'loadeddata', 60000, `${file.name} cannot be played by this browser (its format or codec); H.264 MP4 or WebM work.`);
    video.src = blobURL;
    await loaded;
    const duration = video.duration;
    if (!Number.isFinite(duration) || duration <= 0) fail(`${file.name}: the browser gives no duration for this video.`);
    if (duration > MAX_DURATION_S) fail(`${file.name} is ${duration.toFixed(0)} s long; the page takes videos of at most 2 minutes: cut it to the rises.`);
    const W = video.videoWidth, H = video.videoHeight;
    if (!W || !H) fail(`${file.name} has no picture.`);
    canvas.width = W; canvas.height = H;
    $('#pose-view').hidden = false;
    const n = Math.max(1, Math.floor(duration * rate + 1e-6));
    series = { format: 'sitstand-keypoints', version: 1, model: 'blazepose', image_width_px: W, image_height_px: H, frames: [] };
    stats = { quality: [], frames: n, with_pose: 0, low: 0, rate_hz: rate, model: model === 0 ? 'lite' : 'full', inference: cpu ? 'cpu' : 'gpu', seconds: 0, seek_s: 0, pose_s: 0 };
    progress.max = n; progress.value = 0;
    status.textContent = 'Loading the pose estimator…';
    const pose = await getPose(model, cpu);
    // A new video: the tracking of the last one forgotten, and its timestamps after the last's.
    pose.reset();
    stampBase = stampLast + 1000;
    scrub.max = String(n - 1);
    const t0 = performance.now();
    for (let i = 0; i < n; i++) {
      if (stopRequested) fail(`Stopped after ${i} of ${n} frames.`);
      // Frame i covers [i/rate, (i+1)/rate): seek to its middle so that the decoder shows it.
      const time = i / rate;
      const seekTo = seekTime(time);
      const s0 = performance.now();
      await seek(seekTo);
      const s1 = performance.now();
      lastResults = null;
      // The video's own time as the timestamp (ms): the landmarks' smoothing then depends on the
      // frames, not on how long each took here.
      // MediaPipe's timestamps must increase across videos too: each video starts after the last.
      try {
        await pose.send({ image: video }, stampBase + time * 1000);
      } catch (e) {
        poseReady = null; // the estimator is not usable after a failure: made anew next time
        throw e;
      }
      stampLast = stampBase + time * 1000;
      stats.seek_s += (s1 - s0) / 1000;
      stats.pose_s += (performance.now() - s1) / 1000;
      const lm = lastResults && lastResults.poseLandmarks;
      const points = lm && lm.length === 33
        ? lm.map((p) => [round(p.x * W, 1), round(p.y * H, 1), round(Math.min(1, Math.max(0, p.visibility ?? 1)), 3)])
        : new Array(33).fill(null);
      series.frames.push({ time_s: round(time, 4), points });
      const q = lm ? (frameVisibility(points) < LOW_VISIBILITY ? 'low' : 'ok') : 'none';
      stats.quality.push(q);
      if (lm) stats.with_pose += 1;
      if (q === 'low') stats.low += 1;
      draw(i);
      scrub.value = String(i);
      drawStrip(i + 1);
      progress.value = i + 1;
      const el = (performance.now() - t0) / 1000;
      const left = (el / (i + 1)) * (n - i - 1);
      status.textContent = `Pose (${stats.model}, on the ${cpu ? 'processor' : 'graphics'}): frame ${i + 1} of ${n} (${stats.with_pose} with a person), ${(((i + 1) / el) || 0).toFixed(1)} frames/s, about ${Math.ceil(left)} s left.`;
    }
    stats.seconds = (performance.now() - t0) / 1000;
    return stats;
  }

  form.addEventListener('submit', async (ev) => {
    ev.preventDefault();
    errorBox.hidden = true;
    const input = $('#video');
    const file = input.files && input.files[0];
    if (!file) { showError(errorBox, new Error('Choose a video file first.')); input.focus(); return; }
    const rate = Math.min(30, Number($('#video-rate').value) || 30);
    const model = Number($('#video-model').value) === 0 ? 0 : 1;
    const where = $('#video-inference').value;
    const cpu = where === 'cpu' || (where === '' && softwareGraphics());
    $('#analyse-video').disabled = true;
    $('#download-keypoints').disabled = true;
    $('#stop-video').disabled = false;
    $('#results').dataset.ready = 'false';
    form.dataset.state = 'pose';
    stopRequested = false;
    try {
      const st = await estimate(file, rate, model, cpu);
      $('#download-keypoints').disabled = false;
      $('#stop-video').disabled = true;
      const share = st.with_pose / st.frames;
      if (share < MIN_POSE_SHARE) {
        fail(`A person was found in only ${st.with_pose} of ${st.frames} frames (${Math.round(100 * share)} %; at least ${Math.round(100 * MIN_POSE_SHARE)} % are needed). Film the person side-on with the whole body in frame, in good light.`);
      }
      form.dataset.state = 'analysing';
      status.textContent = `Pose in ${st.with_pose} of ${st.frames} frames (${st.frames - st.with_pose} without, ${st.low} with low visibility) in ${st.seconds.toFixed(0)} s; analysing…`;
      const person = {};
      for (const id of ['height_m', 'mass_kg', 'trials']) {
        const v = $(`#${id}`) && $(`#${id}`).value;
        if (v !== undefined && v !== '') person[id] = Number(v);
      }
      const side = $('#video-side').value || null;
      const body = { name: file.name, keypoints: series, side, ...person };
      const answer = await post('/api/keypoints', body);
      window.sitstandRecording.render(answer);
      const rises = answer.recording && answer.recording.rises ? answer.recording.rises.length : new Set(answer.rows.map((r) => r.repetition)).size;
      status.textContent = `Pose in ${st.with_pose} of ${st.frames} frames in ${st.seconds.toFixed(0)} s; ${rises} rise${rises === 1 ? '' : 's'} found.`;
      form.dataset.state = 'done';
      document.querySelector('#rises-title').scrollIntoView({ block: 'start' });
    } catch (e) {
      form.dataset.state = 'error';
      $('#stop-video').disabled = true;
      if (!e.fromPage && !e.status) console.warn(e);
      showError(errorBox, e);
      if (e.argument === 'keypoints' || e.status) $('#results').dataset.ready = 'error';
    } finally {
      $('#analyse-video').disabled = !available;
    }
  });

  window.sitstandVideo = { keypoints: () => series, stats: () => stats, csv: () => (series ? toCSV(series) : null) };
})();

// The monitor page: polls /frames.json (the latest state and the new history
// frames) as fast as it answers (about every 30 ms), keeps the last 6 s of
// flight time, and redraws the 3D view, the plots and the status bar.
'use strict';
const WINDOW_S = 5;
const POLL_MS = 30;
const $ = id => document.getElementById(id);
const DEG = 180 / Math.PI;

let frames = [], lastIndex = -1, epoch = null, state = null, view = null, plots = [], online = true, dragging = false;
let received = 0;
// For tests and measurements: polls done, and per poll the age of the newest datagram when it was drawn.
window.monitorStats = { polls: 0, startMs: performance.now(), ages: [], liveTimes: [], fetchMs: 0, drawMs: 0, render3dMs: 0 };

function num(v, d) { return v === null || v === undefined ? '–' : v.toFixed(d); }

// One line per arm of the airframe (/airframe.json), 6 when it is not known.
function buildPlots(armCount) {
  const xyz = ['x', 'y', 'z'], rpy = ['roll', 'pitch', 'yaw'];
  const arms = Array.from({ length: armCount || 6 }, (_, i) => i);
  const vec = (key, k) => f => f[key] ? f[key][k] : null;
  plots = [
    new Plot($('p_pos'), 'position, set-point dashed', 'm',
             xyz.flatMap((n, k) => [{ label: n, color: XYZ_COLORS[k], get: vec('position_m', k) },
                                    { color: XYZ_COLORS[k], dash: true, width: 1, get: vec('setpoint_position_m', k) }]),
             { minSpan: 0.05 }),
    new Plot($('p_rpy'), 'orientation, set-point dashed', 'deg',
             rpy.flatMap((n, k) => [{ label: n, color: XYZ_COLORS[k], get: vec('orientation_rpy_deg', k) },
                                    { color: XYZ_COLORS[k], dash: true, width: 1, get: vec('setpoint_orientation_rpy_deg', k) }]),
             { minSpan: 2 }),
    new Plot($('p_err'), 'error', '',
             [{ label: 'position mm', color: '#ff9f43', get: f => f.position_error_mm },
              { label: 'orientation deg x10', color: '#a29bfe', get: f => f.orientation_error_deg === null ? null : 10 * f.orientation_error_deg }],
             { minSpan: 1 }),
    new Plot($('p_force'), 'force set-point (world)', 'N',
             xyz.map((n, k) => ({ label: n, color: XYZ_COLORS[k], get: vec('force_world_N', k) })), { minSpan: 1 }),
    new Plot($('p_torque'), 'torque set-point (world)', 'N m',
             xyz.map((n, k) => ({ label: n, color: XYZ_COLORS[k], get: vec('torque_world_Nm', k) })), { minSpan: 0.05 }),
    new Plot($('p_thr'), 'throttle per arm', '',
             arms.map(i => ({ label: String(i), color: ARM_COLORS[i], get: vec('throttle', i) })), { range: [0, 1] }),
    new Plot($('p_arm'), 'arm angle, commanded dashed', 'deg',
             arms.flatMap(i => [{ label: String(i), color: ARM_COLORS[i], get: f => f.arm_angle_rad && f.arm_angle_rad[i] !== null ? DEG * f.arm_angle_rad[i] : null },
                                { color: ARM_COLORS[i], dash: true, width: 1, get: f => f.arm_setpoint_rad && f.arm_setpoint_rad[i] !== null ? DEG * f.arm_setpoint_rad[i] : null }]),
             { minSpan: 5 }),
    new Plot($('p_volt'), 'battery voltage', 'V', [{ label: 'V', color: '#55efc4', get: f => f.voltage_V }], { minSpan: 0.5 }),
    new Plot($('p_cur'), 'motor currents', 'A', arms.map(i => ({ label: String(i), color: ARM_COLORS[i], get: vec('current_A', i) })), { minSpan: 1 }),
    new Plot($('p_rpm'), 'motor speed', 'rpm', arms.map(i => ({ label: String(i), color: ARM_COLORS[i], get: vec('rpm', i) })), { minSpan: 100 }),
  ];
}

function setText(id, text, cls) {
  const e = $(id);
  e.textContent = text;
  e.className = cls || '';
}

function updateBar() {
  const s = state;
  const status = !online ? 'offline' : s ? s.status : 'no_data';
  const badge = $('status');
  badge.className = 'badge ' + status;
  badge.textContent = { live: 'LIVE', no_data: 'NO DATA', replay: 'REPLAY', offline: 'MONITOR OFFLINE' }[status] || status;
  $('nodata').hidden = status === 'live' || status === 'replay';
  $('nodata').textContent = status === 'offline' ? 'MONITOR OFFLINE' : 'NO DATA';
  if (!s) return;
  setText('t', num(s.t_s, 2));
  setText('arm', s.arm_state || '–', s.arm_state === 'faulted' ? 'bad' : s.arm_state === 'armed' ? 'warn' : '');
  setText('fault', s.fault || '–', s.fault && s.fault !== 'none' ? 'bad' : '');
  const lq = s.radio_link_quality_pct === null || s.radio_link_quality_pct === undefined ? '' : ' LQ ' + s.radio_link_quality_pct + ' %';
  setText('radio', (s.radio_link || '–') + lq, s.radio_link && s.radio_link !== 'ok' && s.radio_link !== 'not_used' ? 'bad' : '');
  setText('alloc', s.allocator_status ? s.allocator_status + ' (' + s.iterations + ' it)' : '–',
          s.allocator_status && s.allocator_status !== 'converged' ? 'warn' : '');
  const cur = s.current_A ? s.current_A.reduce((a, b) => a + (b || 0), 0) : null;
  setText('battery', s.voltage_V !== undefined ? num(s.voltage_V, 2) + ' V, ' + num(cur, 1) + ' A' : '–',
          s.voltage_V !== undefined && s.voltage_V !== null && s.voltage_V < 21.0 && s.t_s !== null ? 'warn' : '');
  setText('err', s.position_error_mm !== undefined ? num(s.position_error_mm, 1) + ' mm, ' + num(s.orientation_error_deg, 2) + ' deg' : '–');
  const c = s.counters;
  $('counters').textContent = 'datagrams ' + c.accepted + ' ok, ' + c.rejected + ' rejected' +
      (c.rejected ? ' (' + c.foreign + ' foreign, ' + c.wrong_version + ' version, ' + c.bad_length + ' length, ' + c.bad_field + ' field)' : '') +
      (s.sender_dropped ? ', ' + s.sender_dropped + ' dropped by sender' : '');
  // The followed flight's session and the other flights heard (never mixed into this one).
  const others = s.other_sessions || [];
  const sess = $('session');
  sess.textContent = s.session ? 'session ' + s.session + (others.length
      ? ', ' + c.other_session + ' datagrams of ' + others.length + ' other session' + (others.length > 1 ? 's' : '') +
        ' ignored (' + others.map(o => o.session).join(', ') + ')'
      : '') : '';
  sess.className = 'field small' + (others.length ? ' warn' : '');
  const list = $('eventlist');
  const ev = s.events || [];
  if (list.childElementCount !== ev.length || (ev.length && list.lastChild.textContent !== ev[ev.length - 1].text)) {
    list.innerHTML = '';
    for (const e of ev.slice(-50)) {
      const li = document.createElement('li');
      li.textContent = e.text;
      if (e.text.indexOf('FAULT') >= 0) li.className = 'fault';
      list.appendChild(li);
    }
    $('events').scrollTop = 1e9;
  }
  const r = s.replay;
  $('replaybar').hidden = !r;
  if (r) {
    $('playpause').textContent = r.paused ? 'play' : 'pause';
    const sl = $('slider');
    sl.min = r.start_s; sl.max = r.end_s;
    if (!dragging) sl.value = r.t_s;
    $('replaytime').textContent = num(r.t_s, 2) + ' / ' + num(r.end_s, 2) + ' s at ' + r.speed + 'x';
  }
}

function redraw() {
  const tEnd = state && state.t_s !== null ? state.t_s : (frames.length ? frames[frames.length - 1].t_s : WINDOW_S);
  for (const p of plots) p.draw(frames, tEnd, WINDOW_S);
  if (view) view.update(state, frames.filter(f => f.t_s >= tEnd - WINDOW_S));
  updateBar();
}

async function poll() {
  const pollStart = performance.now();
  try {
    const r = await fetch('/frames.json?after=' + lastIndex, { cache: 'no-store' });
    const j = await r.json();
    window.monitorStats.fetchMs += performance.now() - pollStart;
    online = true;
    if (j.state.epoch !== epoch) { frames = []; epoch = j.state.epoch; }
    for (const f of j.frames) frames.push(f);
    lastIndex = j.last_index;
    state = j.state;
    if (frames.length) {
      const t0 = frames[frames.length - 1].t_s - WINDOW_S - 1;
      let k = 0;
      while (k < frames.length && frames[k].t_s < t0) ++k;
      if (k) frames.splice(0, k);
    }
    received += j.frames.length;
  } catch (e) {
    online = false;
  }
  const d0 = performance.now();
  redraw();
  const st = window.monitorStats;
  st.drawMs += performance.now() - d0;
  st.polls++;
  if (state && state.status === 'live' && state.age_s !== null) {
    // Datagram arrival -> drawn: its age when the monitor answered, plus the fetch and the redraw.
    st.ages.push(1000 * state.age_s + (performance.now() - pollStart));
    st.liveTimes.push(performance.now());
    if (st.ages.length > 1000) { st.ages.shift(); st.liveTimes.shift(); }
  }
  // Polls start every POLL_MS (not POLL_MS after the last one ended), so a slow fetch or
  // redraw does not lower the update rate below 1000 / POLL_MS unless it takes longer itself.
  setTimeout(poll, Math.max(0, POLL_MS - (performance.now() - pollStart)));
}

function animate() {
  const r0 = performance.now();
  if (view) view.render();
  window.monitorStats.render3dMs += performance.now() - r0;
  requestAnimationFrame(animate);
}

async function replay(action, t) {
  await fetch('/replay?action=' + action + (t !== undefined ? '&t=' + t : ''), { method: 'POST' });
}

async function main() {
  let af = null;
  try {
    af = await (await fetch('/airframe.json')).json();
  } catch (e) {
    $('airframe').textContent = 'airframe unavailable: ' + e;
  }
  buildPlots(af && af.arms ? af.arms.length : 0);
  if (af) {
    try {
      $('airframe').textContent = 'airframe ' + af.title + ' (' + af.arms.length + ' arms)';
      view = new View3D($('c3d'), af);
    } catch (e) {
      $('airframe').textContent = '3D view unavailable: ' + e;
    }
  }
  $('playpause').onclick = () => replay(state && state.replay && state.replay.paused ? 'play' : 'pause');
  const sl = $('slider');
  sl.addEventListener('input', () => { dragging = true; replay('seek', sl.value); });
  sl.addEventListener('change', () => { dragging = false; replay('seek', sl.value); });
  window.addEventListener('resize', redraw);
  poll();
  animate();
}

main();

// mmgkit serve: the page of the interactive ship-handling simulator (the interactive mode of the
// Mitsui program system, Hirano et al., section 5 and Figs. 30-32: the trajectory on the left,
// the time histories on the right, orders given while the simulation runs). It talks to the
// server through the JSON API of docs/serve.md: /api/scenario once, /api/state?since=K polled at
// about 10 Hz (every sample is kept here), /api/order and /api/control for the orders.
// Axes as in the scenario files: x north, y east [m]; the chart is drawn north up.
'use strict';

(() => {
  const POLL_MS = 100;          // ~10 Hz
  const POLL_LOST_MS = 1000;    // first retry once the server does not answer
  const POLL_LOST_MAX_MS = 5000;
  const RUDDER_STEP_KEY = 5;    // deg per arrow key

  const $ = (id) => document.getElementById(id);
  const state = {
    scenario: null,
    samples: [],                // every sample received, in order of i
    next: 0,                    // the index of the next sample expected
    total: 0,                   // samples_total of the last answer
    t: 0, status: 'paused', endReason: null, speedUp: 1, autopilot: null, autopilotMode: 'off',
    seen: new Set(),            // 'end' once the end is listed
    eventCount: 0,              // the server's events already listed (it sends them all)
    devices: { thrusters: [], tugs: [] },  // the last state's thrust levels and tug forces
    lost: false,
    landSide: [],               // per bank: +1/-1, the side of the land (away from the ship's start)
  };
  const view = { cx: 0, cy: 0, scale: 1, follow: false, fitted: false };
  let chartDirty = true, historiesDirty = true;

  // ---------------------------------------------------------------- formatting
  function hms(t) {
    if (!Number.isFinite(t)) return '--:--:--';
    const s = Math.max(0, Math.floor(t + 1e-9));
    const h = Math.floor(s / 3600), m = Math.floor((s % 3600) / 60), ss = s % 60;
    return `${String(h).padStart(2, '0')}:${String(m).padStart(2, '0')}:${String(ss).padStart(2, '0')}`;
  }
  function mmss(t) {
    const s = Math.round(t);
    return `${Math.floor(s / 60)}:${String(Math.abs(s % 60)).padStart(2, '0')}`;
  }
  const fix = (v, n) => (v === null || v === undefined || !Number.isFinite(v)) ? '\u2013' : v.toFixed(n);
  const wrap360 = (a) => ((a % 360) + 360) % 360;
  // A heading to n decimals in 0 .. 360 exclusive (359.96 shows as 0.0, not 360.0).
  function headingText(a, n) {
    const t = wrap360(a).toFixed(n);
    return Number(t) >= 360 ? (0).toFixed(n) : t;
  }
  function rudderText(d) {
    if (!Number.isFinite(d)) return '\u2013';
    if (Math.abs(d) < 0.05) return 'MID';
    return `${d < 0 ? 'P' : 'S'} ${Math.abs(d).toFixed(1)}\u00b0`;
  }
  function niceStep(range, target) {
    const raw = range / Math.max(1, target);
    const p = Math.pow(10, Math.floor(Math.log10(raw)));
    const f = raw / p;
    return (f < 1.5 ? 1 : f < 3.5 ? 2 : f < 7.5 ? 5 : 10) * p;
  }
  function fmtTick(v, step) {
    const digits = Math.max(0, -Math.floor(Math.log10(step) + 1e-9));
    return v.toFixed(Math.min(digits, 3));
  }

  // ---------------------------------------------------------------- messages
  let messageTimer = null;
  function showMessage(text, what = 'refused') {
    const m = $('message');
    m.replaceChildren();
    const close = document.createElement('button');
    close.className = 'close'; close.type = 'button'; close.textContent = '\u00d7'; close.title = 'dismiss';
    close.addEventListener('click', () => { m.hidden = true; });
    const when = document.createElement('span');
    when.className = 'when'; when.textContent = `${hms(state.t)} ${what}:`;
    const body = document.createElement('span');
    body.className = 'text'; body.textContent = text;
    m.append(close, when, body);
    m.hidden = false;
    clearTimeout(messageTimer);
    messageTimer = setTimeout(() => { m.hidden = true; }, 30000);
  }
  const oneLine = (yaml) => String(yaml).trim().replace(/\s*\n\s*/g, ' ');
  function logLine(t, text, cls) {
    const li = document.createElement('li');
    li.className = cls;
    const ts = document.createElement('span');
    ts.className = 't'; ts.textContent = hms(t);
    li.append(ts, document.createTextNode(text));
    const list = $('events');
    list.prepend(li);                          // newest first
    while (list.children.length > 500) list.lastChild.remove();
  }
  function setLost(lost, why) {
    if (lost === state.lost) return;
    state.lost = lost;
    const c = $('connection');
    c.hidden = !lost;
    c.textContent = lost ? `The server does not answer (${why}); the page keeps trying.` : '';
  }

  // ---------------------------------------------------------------- HTTP
  async function getJSON(url) {
    const r = await fetch(url, { cache: 'no-store' });
    const body = await r.json().catch(() => null);
    if (!r.ok) throw new Error((body && body.error) || `HTTP ${r.status}`);
    return body;
  }
  async function post(url, obj) {
    let r;
    try {
      r = await fetch(url, { method: 'POST', headers: { 'Content-Type': 'application/json' },
                             body: JSON.stringify(obj) });
    } catch (e) {
      setLost(true, 'no connection');
      showMessage(`the server did not answer (${e.message})`, 'not sent');
      logLine(state.t, `not sent: ${JSON.stringify(obj)}`, 'refused');
      return null;
    }
    const body = await r.json().catch(() => null);
    if (!r.ok || !body || body.error) {
      const text = (body && body.error) || `HTTP ${r.status}`;
      showMessage(text);
      logLine(state.t, `refused ${JSON.stringify(obj)}: ${text}`, 'refused');
      return null;
    }
    return body;
  }
  async function order(obj) {
    const r = await post('/api/order', obj);
    if (r) {
      $('message').hidden = true;
      kickPoll();
    }
    return r;
  }
  async function control(obj) {
    const r = await post('/api/control', obj);
    if (r) { applyControl(r); kickPoll(); }
    return r;
  }
  async function download(url, fallbackName) {
    let r;
    try {
      r = await fetch(url, { cache: 'no-store' });
    } catch (e) {
      showMessage(`the server did not answer (${e.message})`, 'not saved');
      return;
    }
    if (!r.ok) {
      const text = (await r.text().catch(() => '')).trim();
      let err = text;
      try { err = JSON.parse(text).error || text; } catch { /* plain text */ }
      showMessage(err || `${url}: HTTP ${r.status}`, 'not saved');
      return;
    }
    const cd = r.headers.get('Content-Disposition') || '';
    const m = /filename="?([^";]+)"?/.exec(cd);
    const blob = await r.blob();
    const a = document.createElement('a');
    a.href = URL.createObjectURL(blob);
    a.download = m ? m[1] : fallbackName;
    document.body.append(a);
    a.click();
    a.remove();
    setTimeout(() => URL.revokeObjectURL(a.href), 10000);
  }

  // ---------------------------------------------------------------- polling
  let pollTimer = null, polling = false, lostPolls = 0;
  function kickPoll() { if (!polling) { clearTimeout(pollTimer); pollTimer = setTimeout(poll, 0); } }
  async function poll() {
    polling = true;
    let s = null, delay = POLL_MS;
    try {
      s = await getJSON(`/api/state?since=${state.next}`);
      lostPolls = 0;
    } catch (e) {
      setLost(true, e.message || 'error');
      // 1, 2, 4, 5, 5 ... s: the browser logs every failed request itself
      delay = Math.min(POLL_LOST_MAX_MS, POLL_LOST_MS * 2 ** lostPolls++);
    }
    polling = false;
    try {
      if (s) {
        setLost(false);
        ingest(s);
        if (state.total > state.next) delay = 0;  // more to fetch: at once
        else if (s.status === 'ended') delay = 500;
      }
    } finally {
      pollTimer = setTimeout(poll, delay);     // a fault of the page's own still shows as a page error
    }
  }
  function applyControl(c) {
    if (c.status) state.status = c.status;
    if (Number.isFinite(c.speed_up)) state.speedUp = c.speed_up;
    if (Number.isFinite(c.t)) state.t = c.t;
    updateSimButtons();
  }
  function ingest(s) {
    applyControl(s);
    state.endReason = s.end_reason || null;
    state.autopilot = (s.autopilot_deg === null || s.autopilot_deg === undefined) ? null : s.autopilot_deg;
    state.autopilotMode = s.autopilot || (state.autopilot === null ? 'off' : 'heading');
    state.total = s.samples_total || 0;
    if (state.total < state.next || (s.events || []).length < state.eventCount) {
      // Fewer samples than this page holds: the server was restarted; start again from its 0.
      state.samples = []; state.next = 0; state.eventCount = 0; state.seen = new Set();
      $('events').replaceChildren();
      chartDirty = historiesDirty = true;
    }
    let added = 0;
    for (const p of s.samples || []) {
      if (p.i < state.next) continue;          // already have it
      state.samples.push(p);
      state.next = p.i + 1;
      added++;
    }
    // By index, not by text: the same order given twice at one time is listed twice.
    const events = s.events || [];
    for (; state.eventCount < events.length; state.eventCount++) {
      const ev = events[state.eventCount];
      // orders as given (rudder, telegraph ...) plainly, the rest (contacts, groundings) marked
      const isOrder = /^(rudder|revolutions|telegraph|thruster|tug|force|autopilot|track)/.test(ev.what);
      logLine(ev.t, ev.what, isOrder ? 'order' : 'event');
    }
    // The orders given here are in the events too (as the simulation gave them); the count says
    // how many the saved log will hold.
    const no = (s.orders || []).length;
    $('order-count').textContent = no ? `${no} order${no > 1 ? 's' : ''} given here` : 'no orders given yet';
    $('order-count').title = (s.orders || []).map((o) => oneLine(o.yaml)).join('\n');
    if (s.thrusters || s.tugs) {
      state.devices = { thrusters: s.thrusters || [], tugs: s.tugs || [] };
      updateDevices();
    }
    if (s.status === 'ended' && s.end_reason && !state.seen.has('end')) {
      state.seen.add('end');
      logLine(state.t, `ended: ${s.end_reason}`, 'event');
    }
    if (added) {
      chartDirty = historiesDirty = true;
      updateStatus();
    } else {
      $('status-time').textContent = hms(state.t);
    }
  }

  // ---------------------------------------------------------------- status line and controls
  function last() { return state.samples.length ? state.samples[state.samples.length - 1] : null; }
  function setStat(id, text, value, cls) {
    const el = $(id);
    el.textContent = text;
    if (value !== undefined) el.dataset.value = Number.isFinite(value) ? String(value) : '';
    el.className = 'v' + (cls ? ' ' + cls : '');
  }
  function updateStatus() {
    const p = last();
    $('status-time').textContent = hms(p ? p.t : state.t);
    $('status-time').dataset.value = String(p ? p.t : state.t);
    if (!p) return;
    setStat('status-speed', fix(p.speed_kn, 2), p.speed_kn);
    setStat('status-heading', headingText(p.heading_deg, 1), p.heading_deg);  // data-value: the server's number
    setStat('status-rot', fix(p.rot_deg_min, 1), p.rot_deg_min,
            p.rot_deg_min > 0.05 ? 'stbd' : p.rot_deg_min < -0.05 ? 'port' : '');
    setStat('status-rudder', rudderText(p.rudder_deg), p.rudder_deg,
            p.rudder_deg > 0.05 ? 'stbd' : p.rudder_deg < -0.05 ? 'port' : '');
    setStat('status-rpm', fix(p.rpm, 1), p.rpm);
    // Attention marks of the page, not limits of the model: under-keel clearance below 10 % of
    // the draught (the usual rule of thumb for sheltered harbour waters, cf. PIANC WG 121), a
    // bank closer than one beam.
    const d = state.scenario ? state.scenario.ship.d : 0;
    setStat('status-ukc', fix(p.under_keel_m, 2), p.under_keel_m,
            p.under_keel_m !== null && p.under_keel_m < 0.1 * d ? 'alarm' : '');
    setStat('status-bank', fix(p.bank_clearance_m, 0), p.bank_clearance_m,
            p.bank_clearance_m !== null && state.scenario && p.bank_clearance_m < state.scenario.ship.B ? 'alarm' : '');
    $('status-autopilot').textContent = state.autopilotMode === 'track' ? 'track'
      : state.autopilot === null ? 'off' : `${headingText(state.autopilot, 1)}\u00b0`;
    $('rudder-order-shown').textContent = rudderText(p.rudder_order_deg);
    $('rpm-shown').textContent = fix(p.rpm, 1);
    if (!sliderHeld) $('rudder-slider').value = String(Math.round(p.rudder_order_deg));
    for (const b of document.querySelectorAll('#rudder-buttons button')) {
      b.classList.toggle('active', Math.abs(rudderValue(b.dataset.rudder) - p.rudder_order_deg) < 0.05);
    }
  }
  function updateSimButtons() {
    const st = $('status-state');
    st.textContent = `${state.status}${state.status === 'running' ? ' \u00d7' + state.speedUp : ''}`;
    st.className = 'v ' + state.status;
    st.title = state.endReason ? `ended: ${state.endReason}` : '';
    $('run').classList.toggle('active', state.status === 'running');
    $('pause').classList.toggle('active', state.status === 'paused');
    $('run').disabled = $('pause').disabled = state.status === 'ended';
    for (const b of document.querySelectorAll('#speedup button')) {
      b.classList.toggle('active', Number(b.dataset.x) === state.speedUp);
    }
  }
  // The thruster and tug readouts (and the thruster sliders not held) from the server's state:
  // the levels in force, whoever ordered them (the scenario, this page, another one).
  function updateDevices() {
    for (const t of state.devices.thrusters) {
      const d = document.querySelector(`#thrusters .device[data-thruster="${CSS.escape(t.name)}"]`);
      if (!d) continue;
      const r = d.querySelector('input');
      d.querySelector('.val').dataset.value = String(t.thrust_percent);
      if (d.dataset.held === '1') continue;
      d.querySelector('.val').textContent = `${fix(t.thrust_percent, 0)} %`;
      r.value = String(Math.round(t.thrust_percent));
    }
    for (const t of state.devices.tugs) {
      const d = document.querySelector(`#tugs .device[data-tug="${CSS.escape(t.name)}"]`);
      if (!d) continue;
      const val = d.querySelector('.val');
      val.dataset.value = String(t.force_t);
      // Released below 0.05 t, the readout's last digit.
      val.textContent = t.force_t >= 0.05
        ? `${fix(t.force_t, 1)} t at ${fix(t.direction_deg, 0)}\u00b0 ${t.axes}` : 'released';
    }
  }
  function rudderMax() { return state.scenario ? state.scenario.ship.rudder_max_deg : 35; }
  function rudderValue(code) {
    if (code === 'max') return rudderMax();
    if (code === '-max') return -rudderMax();
    return Number(code);
  }
  let sliderHeld = false;
  function readNumber(id, what) {
    const el = $(id);
    const v = el.value.trim() === '' ? NaN : Number(el.value);
    if (!Number.isFinite(v)) { showMessage(`${what}: type a number`, 'not sent'); return null; }
    return v;
  }

  function buildControls(sc) {
    const rmax = sc.ship.rudder_max_deg;
    for (const e of document.querySelectorAll('.rmax')) e.textContent = String(rmax);
    const slider = $('rudder-slider');
    slider.min = String(-rmax); slider.max = String(rmax);
    slider.addEventListener('pointerdown', () => { sliderHeld = true; });
    slider.addEventListener('input', () => { sliderHeld = true; $('rudder-order-shown').textContent = rudderText(Number(slider.value)) + ' \u2026'; });
    slider.addEventListener('change', () => { sliderHeld = false; order({ rudder_deg: Number(slider.value) }); });
    for (const b of document.querySelectorAll('#rudder-buttons button')) {
      b.addEventListener('click', () => order({ rudder_deg: rudderValue(b.dataset.rudder) }));
    }
    const applyRudder = () => { const v = readNumber('rudder-input', 'rudder'); if (v !== null) order({ rudder_deg: v }); };
    $('rudder-apply').addEventListener('click', applyRudder);
    $('rudder-input').addEventListener('keydown', (e) => { if (e.key === 'Enter') applyRudder(); });

    const applyAp = () => { const v = readNumber('ap-input', 'autopilot heading'); if (v !== null) order({ autopilot_deg: v }); };
    $('ap-set').addEventListener('click', applyAp);
    $('ap-input').addEventListener('keydown', (e) => { if (e.key === 'Enter') applyAp(); });
    $('ap-off').addEventListener('click', () => order({ autopilot: 'off' }));

    // Telegraph as on the bridge: ahead above, stop in the middle, astern below; within a row
    // the orders from dead slow to full. The names are the scenario's (data-order).
    const tg = $('telegraph');
    const names = sc.telegraph || [];
    const rank = (n) => ['dead_slow', 'slow', 'half', 'full'].findIndex((p) => n === `${p}_ahead` || n === `${p}_astern`);
    const mk = (n, cls, text) => {
      const b = document.createElement('button');
      b.type = 'button'; b.dataset.order = n; b.className = cls; b.title = n.replace(/_/g, ' ');
      b.textContent = text;
      b.addEventListener('click', () => order({ telegraph: n }));
      return b;
    };
    const short = (n) => n.replace(/_(ahead|astern)$/, '').replace('dead_slow', 'D.slow').replace(/_/g, ' ');
    const rowOf = (suffix, label) => {
      const row = names.filter((n) => n.endsWith(suffix)).sort((a, b) => rank(a) - rank(b));
      if (!row.length) return;
      const l = document.createElement('span'); l.className = 'rowlbl'; l.textContent = label;
      tg.append(l);
      for (const n of row) tg.append(mk(n, suffix.slice(1), short(n)));
      for (let k = row.length; k < 4; ++k) tg.append(document.createElement('span'));
    };
    rowOf('_ahead', 'ahead');
    for (const n of names.filter((m) => !m.endsWith('_ahead') && !m.endsWith('_astern'))) {
      tg.append(document.createElement('span'));
      tg.append(mk(n, 'stop', n.replace(/_/g, ' ')));
    }
    rowOf('_astern', 'astern');
    if (!names.length) {
      tg.classList.add('none');
      tg.textContent = 'No telegraph for this ship (her file gives no rated revolutions): order rpm.';
    }
    const applyRpm = () => { const v = readNumber('rpm-input', 'rpm'); if (v !== null) order({ rpm: v }); };
    $('rpm-apply').addEventListener('click', applyRpm);
    $('rpm-input').addEventListener('keydown', (e) => { if (e.key === 'Enter') applyRpm(); });
    if (sc.ship.rated_rpm) $('rpm-input').title = `rated ${sc.ship.rated_rpm} rpm; negative astern`;

    // Thrusters: -100..100 % of the bollard thrust, sent when the slider is let go.
    const th = $('thrusters');
    for (const t of sc.thrusters || []) {
      const d = document.createElement('div');
      d.className = 'device'; d.dataset.thruster = t.name;
      d.innerHTML = `<div class="row"><span class="name"></span><span class="val">0 %</span></div>
        <div class="row"><input type="range" min="-100" max="100" step="5" value="0">
        <button type="button" class="stop">stop</button></div>`;
      d.querySelector('.name').textContent = `${t.name} (${Math.round(t.max_thrust_kN)} kN)`;
      const r = d.querySelector('input'), val = d.querySelector('.val');
      r.setAttribute('aria-label', `${t.name} thruster, % + to starboard`);
      r.addEventListener('input', () => { d.dataset.held = '1'; val.textContent = `${r.value} % \u2026`; });
      const send = async (pct) => {
        d.dataset.held = '1';
        await order({ thruster: t.name, thrust_percent: pct });
        // Accepted or refused, the readout and slider show the server's level again.
        d.dataset.held = '';
        updateDevices();
      };
      r.addEventListener('change', () => send(Number(r.value)));
      d.querySelector('.stop').addEventListener('click', () => send(0));
      th.append(d);
    }
    $('thrusters-group').hidden = !(sc.thrusters || []).length;

    // Tugs: force [t], direction [deg] from the bow (ship) or from north (earth).
    const tu = $('tugs');
    for (const t of sc.tugs || []) {
      const d = document.createElement('div');
      d.className = 'device'; d.dataset.tug = t.name;
      d.innerHTML = `<div class="row"><span class="name"></span><span class="val">released</span></div>
        <div class="row"><input type="number" class="short force" min="0" step="1" value="0" title="force [t]">t
        <input type="number" class="short dir" step="5" value="90" title="direction [deg]">&deg;
        <select class="axes"><option value="ship">ship</option><option value="earth">earth</option></select>
        <button type="button" class="apply">Push</button><button type="button" class="release">Release</button></div>`;
      d.querySelector('.name').textContent = `${t.name} (${fix(t.bollard_pull_t, 1)} t)`;
      const f = d.querySelector('.force'), dir = d.querySelector('.dir'), ax = d.querySelector('.axes');
      const val = d.querySelector('.val');
      f.max = String(t.bollard_pull_t);
      const send = async (force) => {
        const dv = Number(dir.value);
        if (!Number.isFinite(force) || !Number.isFinite(dv)) { showMessage(`${t.name}: force and direction must be numbers`, 'not sent'); return; }
        await order({ tug: t.name, force_t: force, direction_deg: dv, axes: ax.value });
        updateDevices();  // the readout is the server's: the force as it builds up
      };
      d.querySelector('.apply').addEventListener('click', () => send(f.value.trim() === '' ? NaN : Number(f.value)));
      d.querySelector('.release').addEventListener('click', () => { f.value = '0'; send(0); });
      tu.append(d);
    }
    $('tugs-group').hidden = !(sc.tugs || []).length;

    // Simulation
    $('run').addEventListener('click', () => control({ run: true }));
    $('pause').addEventListener('click', () => control({ run: false }));
    const su = $('speedup');
    for (const x of [1, 2, 5, 10, 20, 50]) {
      if (x > (sc.speed_up_max || 50)) continue;
      const b = document.createElement('button');
      b.type = 'button'; b.dataset.x = String(x); b.textContent = `\u00d7${x}`;
      b.addEventListener('click', () => control({ speed_up: x }));
      su.append(b);
    }
    const stem = (sc.name || 'mmgkit').replace(/[^A-Za-z0-9]+/g, '_').replace(/^_|_$/g, '').toLowerCase();
    $('save-log').addEventListener('click', () => download('/api/log.yaml', `${stem}_orders.yaml`));
    $('save-track').addEventListener('click', () => download('/api/history.csv', `${stem}_track.csv`));

    $('follow').addEventListener('change', () => { view.follow = $('follow').checked; chartDirty = true; });
    $('fit').addEventListener('click', () => { fitChart(); });
    $('ghost-every').addEventListener('change', () => { chartDirty = true; });
    $('window').addEventListener('change', () => { historiesDirty = true; });

    document.addEventListener('keydown', onKey);
    // A button clicked with the mouse gives the focus back, so that the keys keep working.
    document.addEventListener('click', (e) => {
      const b = e.target.closest && e.target.closest('button');
      if (b && e.detail > 0) b.blur();
    });
  }

  function onKey(e) {
    const tag = (e.target && e.target.tagName) || '';
    const type = tag === 'INPUT' ? e.target.type : '';
    // Typing fields and sliders keep their keys; a checkbox and a button only Space and Enter.
    if ((tag === 'INPUT' && type !== 'checkbox') || tag === 'SELECT' || tag === 'TEXTAREA') return;
    if ((tag === 'BUTTON' || type === 'checkbox') && (e.key === ' ' || e.key === 'Enter')) return;
    if (e.ctrlKey || e.metaKey || e.altKey) return;
    const p = last();
    const cur = p ? p.rudder_order_deg : 0;
    const rmax = rudderMax();
    const clampR = (v) => Math.max(-rmax, Math.min(rmax, v));
    let handled = true;
    switch (e.key) {
      case 'ArrowLeft': order({ rudder_deg: e.shiftKey ? -rmax : clampR(cur - RUDDER_STEP_KEY) }); break;
      case 'ArrowRight': order({ rudder_deg: e.shiftKey ? rmax : clampR(cur + RUDDER_STEP_KEY) }); break;
      case 'm': case 'M': order({ rudder_deg: 0 }); break;
      case ' ': control({ run: state.status !== 'running' }); break;
      case 'f': case 'F': $('follow').checked = view.follow = !view.follow; chartDirty = true; break;
      case '0': fitChart(); break;
      case '+': case '=': zoomAt(1.5, null); break;
      case '-': zoomAt(1 / 1.5, null); break;
      default: handled = false;
    }
    if (handled) e.preventDefault();
  }

  // ---------------------------------------------------------------- canvases
  function sizeCanvas(c) {
    const dpr = window.devicePixelRatio || 1;
    const w = Math.max(1, Math.round(c.clientWidth * dpr)), h = Math.max(1, Math.round(c.clientHeight * dpr));
    if (c.width !== w || c.height !== h) { c.width = w; c.height = h; }
    const ctx = c.getContext('2d');
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    return { ctx, w: c.clientWidth, h: c.clientHeight };
  }

  // ---------------------------------------------------------------- chart
  // screen = centre + scale * (east, -north)
  const chart = $('chart');
  const toScreen = (x, y, W, H) => [W / 2 + (y - view.cy) * view.scale, H / 2 - (x - view.cx) * view.scale];
  const toWorld = (sx, sy, W, H) => [view.cx - (sy - H / 2) / view.scale, view.cy + (sx - W / 2) / view.scale];

  function chartBounds() {
    const sc = state.scenario;
    let x0 = Infinity, x1 = -Infinity, y0 = Infinity, y1 = -Infinity;
    const add = (x, y) => { x0 = Math.min(x0, x); x1 = Math.max(x1, x); y0 = Math.min(y0, y); y1 = Math.max(y1, y); };
    for (const b of sc.banks || []) for (const [x, y] of b.points) add(x, y);
    for (const c of (sc.depth && sc.depth.contours) || []) for (const s of c.segments) for (const [x, y] of s) add(x, y);
    for (const [x, y] of sc.waypoints || []) add(x, y);
    for (const p of state.samples) add(p.x, p.y);
    if (!Number.isFinite(x0)) { add(-sc.ship.L * 3, -sc.ship.L * 3); add(sc.ship.L * 3, sc.ship.L * 3); }
    const p = state.samples[0];
    if (p) { add(p.x - sc.ship.L, p.y - sc.ship.L); add(p.x + sc.ship.L, p.y + sc.ship.L); }
    return { x0, x1, y0, y1 };
  }
  function fitChart() {
    const W = chart.clientWidth, H = chart.clientHeight;
    if (W <= 60 || H <= 70) return;  // not laid out yet (hidden): fitted at the next frame
    const b = chartBounds();
    view.cx = (b.x0 + b.x1) / 2; view.cy = (b.y0 + b.y1) / 2;
    const sx = (W - 60) / Math.max(1, b.y1 - b.y0), sy = (H - 70) / Math.max(1, b.x1 - b.x0);
    view.scale = Math.min(sx, sy);
    view.fitted = true;
    chartDirty = true;
  }
  function zoomAt(f, at) {
    const W = chart.clientWidth, H = chart.clientHeight;
    const [sx, sy] = at || [W / 2, H / 2];
    const [wx, wy] = toWorld(sx, sy, W, H);
    view.scale = Math.max(1e-4, Math.min(200, view.scale * f));
    // keep the world point under the pointer where it was
    view.cx = wx + (sy - H / 2) / view.scale;
    view.cy = wy - (sx - W / 2) / view.scale;
    chartDirty = true;
  }
  function installChartInput() {
    chart.addEventListener('wheel', (e) => {
      e.preventDefault();
      const r = chart.getBoundingClientRect();
      zoomAt(Math.exp(-e.deltaY * 0.0015), [e.clientX - r.left, e.clientY - r.top]);
    }, { passive: false });
    let drag = null;
    chart.addEventListener('pointerdown', (e) => {
      drag = { x: e.clientX, y: e.clientY, cx: view.cx, cy: view.cy };
      chart.setPointerCapture(e.pointerId);
      chart.classList.add('dragging');
    });
    chart.addEventListener('pointermove', (e) => {
      const r = chart.getBoundingClientRect();
      const [wx, wy] = toWorld(e.clientX - r.left, e.clientY - r.top, chart.clientWidth, chart.clientHeight);
      $('chart-readout').textContent = `x ${wx.toFixed(0)} m N, y ${wy.toFixed(0)} m E`;
      if (!drag) return;
      const dx = e.clientX - drag.x, dy = e.clientY - drag.y;
      if (view.follow && Math.hypot(dx, dy) > 3) { view.follow = false; $('follow').checked = false; }
      view.cy = drag.cy - dx / view.scale;
      view.cx = drag.cx + dy / view.scale;
      chartDirty = true;
    });
    const end = () => { drag = null; chart.classList.remove('dragging'); };
    chart.addEventListener('pointerup', end);
    chart.addEventListener('pointercancel', end);
    chart.addEventListener('pointerleave', () => { $('chart-readout').textContent = ''; });
  }

  // Side of the polyline on which (px, py) lies: + to the right of its direction (screen or world
  // alike, since both are right-handed the same way with x north, y east).
  function sideOf(points, px, py) {
    let best = Infinity, side = 1;
    for (let k = 0; k + 1 < points.length; ++k) {
      const [ax, ay] = points[k], [bx, by] = points[k + 1];
      const dx = bx - ax, dy = by - ay, l2 = dx * dx + dy * dy || 1;
      const s = Math.max(0, Math.min(1, ((px - ax) * dx + (py - ay) * dy) / l2));
      const qx = ax + s * dx - px, qy = ay + s * dy - py;
      const d2 = qx * qx + qy * qy;
      if (d2 < best) { best = d2; side = Math.sign(dx * (py - ay) - dy * (px - ax)) || 1; }
    }
    return side;
  }
  function computeLandSides() {
    const sc = state.scenario, p0 = state.samples[0];
    state.landSide = (sc.banks || []).map((b) => (p0 ? -sideOf(b.points, p0.x, p0.y) : 0));
  }

  function shipPolygon(p, W, H) {
    const ps = (p.heading_deg * Math.PI) / 180, c = Math.cos(ps), s = Math.sin(ps);
    return state.scenario.ship.outline.map(([xf, ys]) =>
      toScreen(p.x + xf * c - ys * s, p.y + xf * s + ys * c, W, H));
  }

  function drawChart() {
    const { ctx, w: W, h: H } = sizeCanvas(chart);
    const sc = state.scenario;
    ctx.fillStyle = '#eaf3fa';
    ctx.fillRect(0, 0, W, H);
    if (!sc) return;
    const p = last();
    if (view.follow && p) { view.cx = p.x; view.cy = p.y; }

    // grid, labelled in metres (north up)
    const [xTop, yLeft] = toWorld(0, 0, W, H), [xBot, yRight] = toWorld(W, H, W, H);
    const step = niceStep(Math.max(yRight - yLeft, xTop - xBot), 8);
    ctx.lineWidth = 1;
    ctx.strokeStyle = '#cfdeea';
    ctx.fillStyle = '#5b6f82';
    ctx.font = '10px system-ui, sans-serif';
    ctx.beginPath();
    for (let y = Math.ceil(yLeft / step) * step; y <= yRight; y += step) {
      const [sx] = toScreen(0, y, W, H);
      ctx.moveTo(Math.round(sx) + 0.5, 0); ctx.lineTo(Math.round(sx) + 0.5, H);
    }
    for (let x = Math.ceil(xBot / step) * step; x <= xTop; x += step) {
      const [, sy] = toScreen(x, 0, W, H);
      ctx.moveTo(0, Math.round(sy) + 0.5); ctx.lineTo(W, Math.round(sy) + 0.5);
    }
    ctx.stroke();

    // depth contours, labelled; those at or above the draught (no water under the keel) in brown
    const d = sc.ship.d;
    const labels = [];
    for (const c of (sc.depth && sc.depth.contours) || []) {
      const danger = c.level_m <= d * 1.1;
      ctx.strokeStyle = danger ? '#a0522d' : '#3d7fb8';
      ctx.lineWidth = danger ? 1.6 : 1;
      ctx.setLineDash(danger ? [] : [5, 3]);
      ctx.beginPath();
      for (const [[ax, ay], [bx, by]] of c.segments) {
        const [sx0, sy0] = toScreen(ax, ay, W, H), [sx1, sy1] = toScreen(bx, by, W, H);
        ctx.moveTo(sx0, sy0); ctx.lineTo(sx1, sy1);
      }
      ctx.stroke();
      // a label every ~180 px along the segments
      let lastLab = null;
      for (const [[ax, ay], [bx, by]] of c.segments) {
        const [sx, sy] = toScreen((ax + bx) / 2, (ay + by) / 2, W, H);
        if (sx < 20 || sy < 40 || sx > W - 20 || sy > H - 20) continue;
        if (lastLab && Math.hypot(sx - lastLab[0], sy - lastLab[1]) < 180) continue;
        if (labels.some(([lx, ly]) => Math.hypot(sx - lx, sy - ly) < 40)) continue;
        lastLab = [sx, sy];
        labels.push([sx, sy, `${+c.level_m.toFixed(1)} m`, danger]);
      }
    }
    ctx.setLineDash([]);
    ctx.font = '11px system-ui, sans-serif';
    ctx.textAlign = 'center'; ctx.textBaseline = 'middle';
    for (const [sx, sy, text, danger] of labels) {
      const tw = ctx.measureText(text).width;
      ctx.fillStyle = 'rgba(234,243,250,.9)';
      ctx.fillRect(sx - tw / 2 - 2, sy - 7, tw + 4, 14);
      ctx.fillStyle = danger ? '#8b3f17' : '#2d6a9f';
      ctx.fillText(text, sx, sy);
    }

    // banks: the land side (away from the ship's start) shaded
    (sc.banks || []).forEach((b, k) => {
      const pts = b.points.map(([x, y]) => toScreen(x, y, W, H));
      const side = state.landSide[k] || 0;
      if (side && pts.length >= 2) {
        // every vertex offset by a band wider than the view, along the averaged normal
        const band = Math.max(W, H) * 2;
        const off = pts.map((q, i) => {
          const a = pts[Math.max(0, i - 1)], c2 = pts[Math.min(pts.length - 1, i + 1)];
          let tx = c2[0] - a[0], ty = c2[1] - a[1];
          const l = Math.hypot(tx, ty) || 1; tx /= l; ty /= l;
          // the world side where cross(direction, point) > 0 is the screen side of the normal
          // (-ty, tx): the mapping (x, y) -> (y, -x) keeps the sign of the cross product
          return [q[0] - ty * band * side, q[1] + tx * band * side];
        });
        ctx.fillStyle = '#e3dcc4';
        ctx.beginPath();
        ctx.moveTo(pts[0][0], pts[0][1]);
        for (const q of pts) ctx.lineTo(q[0], q[1]);
        for (let i = off.length - 1; i >= 0; --i) ctx.lineTo(off[i][0], off[i][1]);
        ctx.closePath();
        ctx.fill();
      }
      ctx.strokeStyle = '#5a4a2a'; ctx.lineWidth = 2.2;
      ctx.beginPath();
      pts.forEach(([sx, sy], i) => (i ? ctx.lineTo(sx, sy) : ctx.moveTo(sx, sy)));
      ctx.stroke();
      if (b.name && pts.length >= 2) {
        // the name along the middle segment, on the land side (or above the line)
        const k0 = Math.floor((pts.length - 1) / 2), a0 = pts[k0], a1 = pts[k0 + 1];
        let tx = a1[0] - a0[0], ty = a1[1] - a0[1];
        const l = Math.hypot(tx, ty) || 1; tx /= l; ty /= l;
        const nx = -ty * (side || -1), ny = tx * (side || -1);
        const mx = Math.max(40, Math.min(W - 40, (a0[0] + a1[0]) / 2 + 10 * nx));
        const my = Math.max(50, Math.min(H - 30, (a0[1] + a1[1]) / 2 + 10 * ny));
        let ang = Math.atan2(ty, tx);
        if (ang > Math.PI / 2) ang -= Math.PI;
        if (ang < -Math.PI / 2) ang += Math.PI;
        ctx.save();
        ctx.translate(mx, my);
        ctx.rotate(ang);
        ctx.fillStyle = '#5a4a2a'; ctx.font = 'italic 11px system-ui, sans-serif';
        ctx.textAlign = 'center'; ctx.textBaseline = 'middle';
        ctx.fillText(b.name, 0, 0);
        ctx.restore();
      }
    });

    // waypoints and legs
    const wps = sc.waypoints || [];
    if (wps.length) {
      ctx.strokeStyle = '#b0169a'; ctx.lineWidth = 1.5; ctx.setLineDash([8, 4]);
      ctx.beginPath();
      wps.forEach(([x, y], i) => { const [sx, sy] = toScreen(x, y, W, H); i ? ctx.lineTo(sx, sy) : ctx.moveTo(sx, sy); });
      ctx.stroke(); ctx.setLineDash([]);
      ctx.font = '11px system-ui, sans-serif'; ctx.textAlign = 'left'; ctx.textBaseline = 'bottom';
      wps.forEach(([x, y], i) => {
        const [sx, sy] = toScreen(x, y, W, H);
        ctx.beginPath(); ctx.arc(sx, sy, 5, 0, 2 * Math.PI);
        ctx.fillStyle = '#fff'; ctx.fill(); ctx.stroke();
        ctx.fillStyle = '#8a1178'; ctx.fillText(`WP${i + 1}`, sx + 7, sy - 3);
      });
    }

    // track, and the ship's outline every N minutes along it (a plotting sheet)
    const S = state.samples;
    if (S.length > 1) {
      ctx.strokeStyle = '#1b2430'; ctx.lineWidth = 1.4;
      ctx.beginPath();
      let lx = NaN, ly = NaN;
      S.forEach((q, i) => {
        const [sx, sy] = toScreen(q.x, q.y, W, H);
        if (i === 0) ctx.moveTo(sx, sy);
        else if (i === S.length - 1 || Math.abs(sx - lx) + Math.abs(sy - ly) > 1.5) ctx.lineTo(sx, sy);
        else return;
        lx = sx; ly = sy;
      });
      ctx.stroke();
    }
    const every = Number($('ghost-every').value) * 60;
    if (every > 0 && S.length) {
      ctx.lineWidth = 1; ctx.font = '10px system-ui, sans-serif'; ctx.textAlign = 'left'; ctx.textBaseline = 'middle';
      let nextT = 0, lastLabel = null;
      for (const q of S) {
        if (q.t + 1e-9 < nextT) continue;
        nextT = (Math.floor(q.t / every + 1e-9) + 1) * every;
        if (q === S[S.length - 1]) break;
        const poly = shipPolygon(q, W, H);
        ctx.strokeStyle = '#44607c'; ctx.fillStyle = 'rgba(68,96,124,.07)';
        ctx.beginPath(); poly.forEach(([sx, sy], i) => (i ? ctx.lineTo(sx, sy) : ctx.moveTo(sx, sy)));
        ctx.closePath(); ctx.fill(); ctx.stroke();
        const [sx, sy] = toScreen(q.x, q.y, W, H);
        if (!lastLabel || Math.hypot(sx - lastLabel[0], sy - lastLabel[1]) > 60) {
          const rx = Math.max(...poly.map((v) => v[0]));
          ctx.fillStyle = '#2f4a63';
          ctx.fillText(mmss(q.t), rx + 4, sy);
          lastLabel = [sx, sy];
        }
      }
    }

    // the ship now: outline to scale, heading line and 1-minute velocity vector over ground
    if (p) {
      const ps = (p.heading_deg * Math.PI) / 180;
      const [sx, sy] = toScreen(p.x, p.y, W, H);
      const L = sc.ship.L;
      const [hx, hy] = toScreen(p.x + 1.5 * L * Math.cos(ps), p.y + 1.5 * L * Math.sin(ps), W, H);
      ctx.strokeStyle = '#1b2430'; ctx.lineWidth = 1; ctx.setLineDash([2, 3]);
      ctx.beginPath(); ctx.moveTo(sx, sy); ctx.lineTo(hx, hy); ctx.stroke(); ctx.setLineDash([]);
      // over the ground (the server adds the current); u, v alone are through the water
      const vn = Number.isFinite(p.vn) ? p.vn : p.u * Math.cos(ps) - p.v * Math.sin(ps);
      const ve = Number.isFinite(p.ve) ? p.ve : p.u * Math.sin(ps) + p.v * Math.cos(ps);
      const [vx, vy] = toScreen(p.x + 60 * vn, p.y + 60 * ve, W, H);
      ctx.strokeStyle = '#0a7d38'; ctx.lineWidth = 2;
      ctx.beginPath(); ctx.moveTo(sx, sy); ctx.lineTo(vx, vy); ctx.stroke();
      const poly = shipPolygon(p, W, H);
      ctx.fillStyle = 'rgba(230,120,20,.85)'; ctx.strokeStyle = '#6b3000'; ctx.lineWidth = 1.4;
      ctx.beginPath(); poly.forEach(([qx, qy], i) => (i ? ctx.lineTo(qx, qy) : ctx.moveTo(qx, qy)));
      ctx.closePath(); ctx.fill(); ctx.stroke();
      // where the tugs are made fast (ship axes: x forward, y to starboard)
      if (L * view.scale >= 40) {
        ctx.fillStyle = '#1b2430'; ctx.font = '10px system-ui, sans-serif'; ctx.textAlign = 'left'; ctx.textBaseline = 'middle';
        for (const t of sc.tugs || []) {
          if (!Number.isFinite(t.x_m) || !Number.isFinite(t.y_m)) continue;
          const c = Math.cos(ps), s2 = Math.sin(ps);
          const [tx, ty] = toScreen(p.x + t.x_m * c - t.y_m * s2, p.y + t.x_m * s2 + t.y_m * c, W, H);
          ctx.beginPath(); ctx.arc(tx, ty, 3, 0, 2 * Math.PI); ctx.fill();
        }
      }
      if (L * view.scale < 14) {            // too small to see: a marker around it
        ctx.beginPath(); ctx.arc(sx, sy, 7, 0, 2 * Math.PI); ctx.strokeStyle = '#d35400'; ctx.lineWidth = 2; ctx.stroke();
      }
    }

    drawScaleBar(ctx, W, H);
    drawNorthArrow(ctx, W);
    // grid labels on top of everything, along the bottom and left edges
    ctx.font = '10px system-ui, sans-serif'; ctx.fillStyle = '#3f5366';
    ctx.textAlign = 'center'; ctx.textBaseline = 'bottom';
    for (let y = Math.ceil(yLeft / step) * step; y <= yRight; y += step) {
      const [sx] = toScreen(0, y, W, H);
      if (sx < 30 || sx > W - 30) continue;
      ctx.fillText(`${fmtTick(y, step)}`, sx, H - 2);
    }
    ctx.textAlign = 'left'; ctx.textBaseline = 'middle';
    for (let x = Math.ceil(xBot / step) * step; x <= xTop; x += step) {
      const [, sy] = toScreen(x, 0, W, H);
      if (sy < 40 || sy > H - 20) continue;
      ctx.fillText(`${fmtTick(x, step)}`, 3, sy - 6);
    }
    const cap = `grid ${step >= 1000 ? step / 1000 + ' km' : step + ' m'}: x north (left), y east (bottom) [m]`;
    ctx.font = '10px system-ui, sans-serif';
    const cw = ctx.measureText(cap).width;
    ctx.fillStyle = 'rgba(255,255,255,.85)'; ctx.fillRect(W - cw - 10, H - 30, cw + 8, 14);
    ctx.fillStyle = '#3f5366'; ctx.textAlign = 'right'; ctx.textBaseline = 'bottom';
    ctx.fillText(cap, W - 6, H - 17);
  }
  function drawScaleBar(ctx, W, H) {
    const target = Math.min(160, W / 4) / view.scale;
    const len = niceStep(target, 1);
    const px = len * view.scale;
    const x0 = 40, y0 = H - 34;
    ctx.fillStyle = 'rgba(255,255,255,.85)'; ctx.fillRect(x0 - 6, y0 - 16, px + 12, 26);
    ctx.strokeStyle = '#1b2430'; ctx.lineWidth = 1;
    for (let k = 0; k < 4; ++k) {
      ctx.fillStyle = k % 2 ? '#fff' : '#1b2430';
      ctx.fillRect(x0 + (k * px) / 4, y0, px / 4, 5);
    }
    ctx.strokeRect(x0, y0, px, 5);
    ctx.fillStyle = '#1b2430'; ctx.font = '11px system-ui, sans-serif'; ctx.textAlign = 'center'; ctx.textBaseline = 'bottom';
    ctx.fillText('0', x0, y0 - 1);
    ctx.fillText(len >= 1000 ? `${len / 1000} km` : `${len} m`, x0 + px, y0 - 1);
  }
  function drawNorthArrow(ctx, W) {
    const cx = W - 28, cy = 50;
    ctx.fillStyle = 'rgba(255,255,255,.85)';
    ctx.beginPath(); ctx.arc(cx, cy, 18, 0, 2 * Math.PI); ctx.fill();
    ctx.strokeStyle = '#1b2430'; ctx.lineWidth = 1; ctx.stroke();
    ctx.beginPath(); ctx.moveTo(cx, cy - 14); ctx.lineTo(cx + 6, cy + 8); ctx.lineTo(cx, cy + 3); ctx.closePath();
    ctx.fillStyle = '#1b2430'; ctx.fill();
    ctx.beginPath(); ctx.moveTo(cx, cy - 14); ctx.lineTo(cx - 6, cy + 8); ctx.lineTo(cx, cy + 3); ctx.closePath();
    ctx.stroke();
    ctx.font = 'bold 11px system-ui, sans-serif'; ctx.textAlign = 'center'; ctx.textBaseline = 'bottom';
    ctx.fillStyle = '#1b2430'; ctx.fillText('N', cx, cy - 18);
  }

  // ---------------------------------------------------------------- time histories
  // [key, title, unit, field(s), minimum span of the y axis, fixed range or null]
  let panels = [];
  function buildPanels(sc) {
    const rm = sc.ship.rudder_max_deg;
    const defs = [
      { key: 'speed', title: 'Speed', unit: 'kn', f: ['speed_kn'], span: 1 },
      { key: 'heading', title: 'Heading', unit: 'deg', f: ['heading_deg'], span: 10, heading: true },
      { key: 'rot', title: 'Rate of turn', unit: 'deg/min', f: ['rot_deg_min'], span: 5, zero: true },
      { key: 'rudder', title: 'Rudder (actual, order dashed)', unit: 'deg', f: ['rudder_deg', 'rudder_order_deg'], fixed: [-rm, rm], zero: true },
      { key: 'rpm', title: 'Propeller', unit: 'rpm', f: ['rpm'], span: 10, zero: true },
      { key: 'roll', title: 'Roll', unit: 'deg', f: ['roll_deg'], span: 1, zero: true },
    ];
    // Deep water: no uniform depth and contours without segments (the server sends both levels).
    const hasDepth = sc.depth && (sc.depth.uniform_m !== null && sc.depth.uniform_m !== undefined ||
                                  (sc.depth.contours || []).some((c) => c.segments.length));
    if (hasDepth) defs.push({ key: 'ukc', title: 'Under-keel clearance', unit: 'm', f: ['under_keel_m'], span: 1, zero: true });
    if ((sc.banks || []).length) defs.push({ key: 'bank', title: 'Bank clearance', unit: 'm', f: ['bank_clearance_m'], span: 20, zero: true });
    const host = $('histories');
    host.replaceChildren();
    panels = defs.map((d) => {
      const c = document.createElement('canvas');
      c.dataset.series = d.key;
      c.setAttribute('role', 'img');
      c.setAttribute('aria-label', `${d.title} [${d.unit}] against time`);
      host.append(c);
      return { ...d, canvas: c };
    });
    $('stat-ukc').hidden = !hasDepth;
    $('stat-bank').hidden = !(sc.banks || []).length;
  }
  function lowerBound(S, t) {
    let lo = 0, hi = S.length;
    while (lo < hi) { const m = (lo + hi) >> 1; if (S[m].t < t) lo = m + 1; else hi = m; }
    return lo;
  }
  function drawHistories() {
    const S = state.samples;
    const win = Number($('window').value);
    const tNow = S.length ? S[S.length - 1].t : 0;
    const t1 = win > 0 ? Math.max(tNow, win) : Math.max(tNow, 60);
    const t0 = win > 0 ? t1 - win : 0;
    const i0 = Math.max(0, lowerBound(S, t0) - 1);
    panels.forEach((pn, k) => drawPanel(pn, S, i0, t0, t1, k === panels.length - 1));
  }
  function drawPanel(pn, S, i0, t0, t1, isLast) {
    const { ctx, w: W, h: H } = sizeCanvas(pn.canvas);
    ctx.fillStyle = '#fff'; ctx.fillRect(0, 0, W, H);
    const left = 44, right = 8, top = 15, bottom = 16;
    const pw = W - left - right, ph = H - top - bottom;
    // y range from the samples shown
    let lo = Infinity, hi = -Infinity, any = false;
    for (let i = i0; i < S.length; ++i) for (const f of pn.f) {
      const v = S[i][f];
      if (v === null || v === undefined || !Number.isFinite(v)) continue;
      any = true; lo = Math.min(lo, v); hi = Math.max(hi, v);
    }
    if (pn.fixed) { lo = Math.min(lo, pn.fixed[0]); hi = Math.max(hi, pn.fixed[1]); }
    if (!any && !pn.fixed) { lo = 0; hi = pn.span; }
    if (pn.zero && !pn.fixed && lo > 0 && lo < (hi - lo) * 0.5) lo = 0;
    if (hi - lo < pn.span) { const m = (hi + lo) / 2; lo = m - pn.span / 2; hi = m + pn.span / 2; }
    const pad = (hi - lo) * (pn.fixed ? 0.04 : 0.08);
    lo -= pad; hi += pad;
    const ys = niceStep(hi - lo, Math.max(2, Math.floor(ph / 22)));
    pn.canvas.dataset.plot = `${left},${top},${pw},${ph}`;   // the plot area [CSS px], for the test
    const X = (t) => left + ((t - t0) / (t1 - t0)) * pw;
    const Y = (v) => top + ph - ((v - lo) / (hi - lo)) * ph;
    // grid and ticks
    ctx.strokeStyle = '#e4e9ee'; ctx.lineWidth = 1;
    ctx.font = '10px system-ui, sans-serif'; ctx.fillStyle = '#4c5866';
    ctx.textAlign = 'right'; ctx.textBaseline = 'middle';
    ctx.beginPath();
    for (let v = Math.ceil(lo / ys) * ys; v <= hi + 1e-9; v += ys) {
      const y = Math.round(Y(v)) + 0.5;
      ctx.moveTo(left, y); ctx.lineTo(left + pw, y);
      const label = pn.heading ? String(Math.round(wrap360(v))).padStart(3, '0') : fmtTick(v, ys);
      ctx.fillText(label, left - 4, y);
    }
    const ts = niceStep((t1 - t0) / 60, Math.max(2, Math.floor(pw / 55))) * 60;
    ctx.textAlign = 'center'; ctx.textBaseline = 'top';
    for (let t = Math.ceil(t0 / ts) * ts; t <= t1 + 1e-9; t += ts) {
      const x = Math.round(X(t)) + 0.5;
      ctx.moveTo(x, top); ctx.lineTo(x, top + ph);
      ctx.fillText(ts >= 60 ? `${+(t / 60).toFixed(2)}` : mmss(t), x, top + ph + 2);
    }
    ctx.stroke();
    if (pn.zero && lo < 0 && hi > 0) {
      ctx.strokeStyle = '#9aa6b2'; ctx.beginPath();
      ctx.moveTo(left, Math.round(Y(0)) + 0.5); ctx.lineTo(left + pw, Math.round(Y(0)) + 0.5); ctx.stroke();
    }
    ctx.strokeStyle = '#8c98a4'; ctx.strokeRect(left + 0.5, top + 0.5, pw, ph);
    // curves: the first field solid, the second (the order) dashed
    ctx.save();
    ctx.beginPath(); ctx.rect(left, top, pw, ph); ctx.clip();
    const colours = ['#1f5fa8', '#d35400'];
    pn.f.forEach((f, j) => {
      ctx.strokeStyle = colours[j]; ctx.lineWidth = j ? 1.2 : 1.6; ctx.setLineDash(j ? [5, 3] : []);
      ctx.beginPath();
      let pen = false, lastX = -Infinity;
      const n = S.length;
      for (let i = i0; i < n; ++i) {
        const v = S[i][f];
        if (v === null || v === undefined || !Number.isFinite(v)) { pen = false; continue; }
        const x = X(S[i].t);
        if (pen && x - lastX < 0.5 && i !== n - 1) continue;   // about two points a pixel
        const y = Y(v);
        if (pen) ctx.lineTo(x, y); else ctx.moveTo(x, y);
        pen = true; lastX = x;
      }
      ctx.stroke();
      // the present value: a dot at the end of the solid curve
      const q = S.length ? S[S.length - 1][f] : null;
      if (j === 0 && q !== null && q !== undefined && Number.isFinite(q)) {
        ctx.setLineDash([]);
        ctx.fillStyle = colours[0];
        ctx.beginPath(); ctx.arc(X(S[S.length - 1].t), Y(q), 3, 0, 2 * Math.PI); ctx.fill();
      }
    });
    ctx.restore();
    ctx.setLineDash([]);
    // title with unit, and the present value
    ctx.fillStyle = '#1b2430'; ctx.font = '600 11px system-ui, sans-serif';
    ctx.textAlign = 'left'; ctx.textBaseline = 'top';
    ctx.fillText(`${pn.title} [${pn.unit}]`, left, 1);
    const p = S.length ? S[S.length - 1] : null;
    if (p) {
      const v = p[pn.f[0]];
      ctx.textAlign = 'right'; ctx.fillStyle = colours[0];
      const text = v === null || v === undefined || !Number.isFinite(v) ? 'n/a'
        : pn.heading ? headingText(v, 1) : v.toFixed(Math.abs(v) >= 100 ? 0 : 1);
      ctx.fillText(text, left + pw, 1);
    }
    if (isLast) {
      ctx.font = '10px system-ui, sans-serif'; ctx.fillStyle = '#4c5866'; ctx.textAlign = 'left'; ctx.textBaseline = 'top';
      ctx.fillText('t [min]', 2, top + ph + 2);
    }
  }

  // ---------------------------------------------------------------- main loop
  function frame() {
    if (state.scenario) {
      if (!view.fitted && chart.clientWidth > 0) fitChart();
      if (chartDirty) { chartDirty = false; drawChart(); }
      if (historiesDirty) { historiesDirty = false; drawHistories(); }
    }
    requestAnimationFrame(frame);
  }
  new ResizeObserver(() => { chartDirty = historiesDirty = true; }).observe(document.body);

  async function start() {
    let sc = null;
    while (!sc) {
      try {
        sc = await getJSON('/api/scenario');
      } catch (e) {
        setLost(true, e.message || 'error');
        await new Promise((r) => setTimeout(r, POLL_LOST_MS));
      }
    }
    setLost(false);
    state.scenario = sc;
    $('scenario-name').textContent = sc.name || '';
    $('title').title = `${sc.name}: ${sc.description || ''}\nship: ${sc.ship.name}, L ${sc.ship.L} m, B ${sc.ship.B} m, d ${sc.ship.d} m; time step ${sc.dt_s} s`;
    document.title = `${sc.name} \u2013 mmgkit serve`;
    buildControls(sc);
    buildPanels(sc);
    installChartInput();
    // the first answer gives the start position: the land side of each bank follows from it
    try { ingest(await getJSON('/api/state?since=0')); } catch (e) { setLost(true, e.message || 'error'); }
    computeLandSides();
    fitChart();
    updateSimButtons();
    logLine(state.t, `loaded: ${sc.ship.name}, L ${sc.ship.L} m, d ${sc.ship.d} m`, 'info');
    for (const w of sc.warnings || []) logLine(state.t, `warning: ${w}`, 'warn');
    poll();
  }
  requestAnimationFrame(frame);
  start();
})();

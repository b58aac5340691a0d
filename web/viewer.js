// SPDX-License-Identifier: Apache-2.0
// The page's side of the viewer: reads a bundle and a log (file inputs, or URL parameters
// ?bundle=URL&log=URL&seed=N&particles=N, which also start the replay), hands them to the Web
// Worker (replay_worker.js) and draws what it sends back: the plan of one floor at a time, the
// particle cloud, the estimate and the truth at the time the slider is at, and a route between
// two clicked points (or ?route=x0,y0,f0,x1,y1,f1). docs/web-viewer.md.
'use strict';

const $ = (id) => document.getElementById(id);
const canvas = $('plan');
const ctx = canvas.getContext('2d');
const worker = new Worker('replay_worker.js');

const state = {
  info: null,       // bundle info: floors, bounds
  plans: [],        // per floor: walls, openings, polygons, rooms, mesh
  floor: 0,         // the floor shown
  followEstimate: true,
  truth: [],        // [t_ms, x, y, floor]
  updates: [],      // {estimate, cloud}
  shown: -1,        // index into updates
  clicks: [],       // route endpoints [x, y, floor]
  route: null,
  routeId: 0,
  done: false,
};

function setStatus(text) { $('status').textContent = text; }

// ---- plan coordinates <-> canvas pixels -------------------------------------------------------

function view() {
  const [minX, minY, maxX, maxY] = state.info.bounds;
  const margin = 20;
  const w = canvas.width - 2 * margin, h = canvas.height - 2 * margin;
  const scale = Math.min(w / Math.max(maxX - minX, 1e-6), h / Math.max(maxY - minY, 1e-6));
  const ox = margin + (w - scale * (maxX - minX)) / 2, oy = margin + (h - scale * (maxY - minY)) / 2;
  return {
    scale,
    px: (x) => ox + (x - minX) * scale,
    py: (y) => canvas.height - (oy + (y - minY) * scale),   // plan y points up
    x: (px) => minX + (px - ox) / scale,
    y: (py) => minY + (canvas.height - py - oy) / scale,
  };
}

// ---- drawing ----------------------------------------------------------------------------------

const polygonFill = ['#f7f7f2', '#ffffff', '#e6f2e6', '#e2e8f0', '#fde8d7'];  // by role (map_bundle.hpp)

function pathOf(v, flat) {
  ctx.beginPath();
  for (let i = 0; i + 1 < flat.length; i += 2) {
    const X = v.px(flat[i]), Y = v.py(flat[i + 1]);
    if (i === 0) ctx.moveTo(X, Y); else ctx.lineTo(X, Y);
  }
  ctx.closePath();
}

function truthAt(tMs) {
  // The ground truth in force at tMs: the newest truth point at or before it.
  let best = null;
  for (const p of state.truth) { if (p[0] <= tMs) best = p; else break; }
  return best;
}

function draw() {
  const rect = canvas.getBoundingClientRect();
  if (canvas.width !== Math.round(rect.width) || canvas.height !== Math.round(rect.height)) {
    canvas.width = Math.round(rect.width);
    canvas.height = Math.round(rect.height);
  }
  ctx.fillStyle = '#fafafa';
  ctx.fillRect(0, 0, canvas.width, canvas.height);
  if (!state.info) return;
  const v = view();
  const plan = state.plans[state.floor];

  for (const p of plan.polygons) {
    pathOf(v, p.points);
    ctx.fillStyle = polygonFill[p.role] || '#eeeeee';
    ctx.fill();
  }
  // The navigation mesh: where people (and particles) can be.
  ctx.fillStyle = 'rgba(66, 153, 225, 0.10)';
  ctx.strokeStyle = 'rgba(66, 153, 225, 0.25)';
  ctx.lineWidth = 0.5;
  for (let i = 0; i + 5 < plan.mesh.length; i += 6) {
    pathOf(v, plan.mesh.slice(i, i + 6));
    ctx.fill();
    ctx.stroke();
  }
  ctx.fillStyle = '#4a5568';
  ctx.font = '11px sans-serif';
  ctx.textAlign = 'center';
  for (const r of plan.rooms) {
    ctx.strokeStyle = 'rgba(74, 85, 104, 0.35)';
    ctx.lineWidth = 1;
    pathOf(v, r.outline);
    ctx.stroke();
    ctx.fillText(r.name || r.id, v.px(r.x), v.py(r.y));
  }
  for (const w of plan.walls) {
    ctx.strokeStyle = w[5] === 2 ? '#63b3ed' : w[5] === 1 ? '#718096' : '#1a202c';
    ctx.lineWidth = Math.max(1, w[4] * v.scale);
    ctx.beginPath();
    ctx.moveTo(v.px(w[0]), v.py(w[1]));
    ctx.lineTo(v.px(w[2]), v.py(w[3]));
    ctx.stroke();
  }
  for (const o of plan.openings) {  // the gap a door or window cuts into its wall
    ctx.strokeStyle = o[4] ? '#fafafa' : '#bee3f8';
    ctx.lineWidth = Math.max(2, 0.3 * v.scale);
    ctx.beginPath();
    ctx.moveTo(v.px(o[0]), v.py(o[1]));
    ctx.lineTo(v.px(o[2]), v.py(o[3]));
    ctx.stroke();
  }

  const u = state.updates[state.shown];
  if (u) {
    const cloud = u.cloud;
    let maxWeight = 0;
    for (let i = 3; i < cloud.length; i += 4) maxWeight = Math.max(maxWeight, cloud[i]);
    for (let i = 0; i + 3 < cloud.length; i += 4) {
      if (cloud[i + 2] !== state.floor) continue;
      ctx.fillStyle = `rgba(214, 158, 46, ${0.25 + 0.75 * (maxWeight > 0 ? cloud[i + 3] / maxWeight : 1)})`;
      ctx.fillRect(v.px(cloud[i]) - 1.5, v.py(cloud[i + 1]) - 1.5, 3, 3);
    }
    // The truth's path so far and where it is now.
    ctx.strokeStyle = 'rgba(47, 133, 90, 0.6)';
    ctx.lineWidth = 2;
    ctx.beginPath();
    let open = false;
    for (const p of state.truth) {
      if (p[0] > u.estimate.t_ms) break;
      if (p[3] !== state.floor) { open = false; continue; }
      if (!open) ctx.moveTo(v.px(p[1]), v.py(p[2])); else ctx.lineTo(v.px(p[1]), v.py(p[2]));
      open = true;
    }
    ctx.stroke();
    const t = truthAt(u.estimate.t_ms);
    if (t && t[3] === state.floor) dot(v, t[1], t[2], 6, '#2f855a');
    const e = u.estimate;
    if (e.fixed && e.floor === state.floor) {  // before its first scan the estimate is only a guess
      ctx.strokeStyle = 'rgba(197, 48, 48, 0.5)';
      ctx.lineWidth = 1;
      ctx.beginPath();
      ctx.arc(v.px(e.x), v.py(e.y), Math.max(3, e.sigma_m * v.scale), 0, 2 * Math.PI);
      ctx.stroke();
      dot(v, e.x, e.y, 6, '#c53030');
    }
  }

  if (state.route && state.route.points.length > 1) {
    ctx.strokeStyle = '#6b46c1';
    ctx.lineWidth = 3;
    ctx.setLineDash([]);
    for (let i = 1; i < state.route.points.length; ++i) {
      const a = state.route.points[i - 1], b = state.route.points[i];
      ctx.globalAlpha = a[3] === state.floor && b[3] === state.floor ? 1 : 0.25;
      ctx.beginPath();
      ctx.moveTo(v.px(a[0]), v.py(a[1]));
      ctx.lineTo(v.px(b[0]), v.py(b[1]));
      ctx.stroke();
    }
    ctx.globalAlpha = 1;
  }
  for (const c of state.clicks) if (c[2] === state.floor) dot(v, c[0], c[1], 5, '#6b46c1');
}

function dot(v, x, y, r, colour) {
  ctx.fillStyle = colour;
  ctx.strokeStyle = 'white';
  ctx.lineWidth = 1.5;
  ctx.beginPath();
  ctx.arc(v.px(x), v.py(y), r, 0, 2 * Math.PI);
  ctx.fill();
  ctx.stroke();
}

// ---- controls ---------------------------------------------------------------------------------

function showFloor(floor) {
  state.floor = floor;
  for (const b of $('floors').children) b.classList.toggle('current', Number(b.dataset.floor) === floor);
  draw();
}

function floorButtons() {
  const box = $('floors');
  box.textContent = '';
  for (const f of state.info.floors) {
    const b = document.createElement('button');
    b.textContent = f.name || f.id;
    b.dataset.floor = f.index;
    b.onclick = () => { state.followEstimate = false; showFloor(f.index); };
    box.appendChild(b);
  }
}

function showUpdate(index) {
  state.shown = index;
  const u = state.updates[index];
  if (!u) return;
  const e = u.estimate;
  $('clock').textContent = `${(e.t_ms / 1000).toFixed(1)} s (update ${e.update})`;
  $('estimate').textContent = !e.fixed ? 'estimate: locating (no scan yet)' :
      `estimate: x ${e.x} m, y ${e.y} m, floor ${e.floor} (p ${e.floor_probability}), ` +
      `sigma ${e.sigma_m} m${e.lost ? ', LOST' : ''}`;
  if (state.followEstimate && e.floor !== state.floor) showFloor(e.floor); else draw();
}

$('time').oninput = () => showUpdate(Number($('time').value));

canvas.onclick = (event) => {
  if (!state.info) return;
  const v = view();
  const rect = canvas.getBoundingClientRect();
  const x = v.x(event.clientX - rect.left), y = v.y(event.clientY - rect.top);
  if (state.clicks.length >= 2) { state.clicks = []; state.route = null; }
  state.clicks.push([x, y, state.floor]);
  if (state.clicks.length === 2) requestRoute(state.clicks[0], state.clicks[1]);
  draw();
};

function requestRoute(from, to) {
  worker.postMessage({ type: 'route', id: ++state.routeId, from, to });
}

window.onresize = draw;

// ---- the worker's messages --------------------------------------------------------------------

worker.onmessage = (event) => {
  const m = event.data;
  if (m.type === 'error') {
    setStatus('Error: ' + m.message);
    document.body.dataset.state = 'error';
  } else if (m.type === 'map') {
    state.info = m.info;
    state.plans = m.plans;
    state.updates = [];
    state.route = null;
    state.clicks = [];
    floorButtons();
    showFloor(0);
    setStatus(`${m.info.building_name || m.info.building_id}: ${m.info.floors.length} floors; replaying…`);
  } else if (m.type === 'truth') {
    state.truth = m.truth;
  } else if (m.type === 'updates') {
    state.updates.push(...m.updates);
    const slider = $('time');
    slider.max = state.updates.length - 1;
    slider.disabled = false;
    slider.value = state.updates.length - 1;
    showUpdate(state.updates.length - 1);
    setStatus(`replaying: ${state.updates.length} updates, ${m.eventsRead} events read`);
  } else if (m.type === 'done') {
    state.done = true;
    const ev = m.evaluation;
    $('result').textContent = JSON.stringify(ev, null, 2);
    setStatus(`done: ${ev.updates} updates of ${ev.events} events in ${m.seconds.toFixed(1)} s`);
    const route = params.get('route');
    if (route) {
      const r = route.split(',').map(Number);
      state.clicks = [[r[0], r[1], r[2]], [r[3], r[4], r[5]]];
      requestRoute(state.clicks[0], state.clicks[1]);
    } else {
      document.body.dataset.state = 'done';
    }
  } else if (m.type === 'route') {
    if (m.id !== state.routeId) return;
    state.route = m.route;
    const r = m.route;
    $('route').textContent = r.status === 'ok' ? `${r.length_m} m, ${r.time_s} s, ${r.points.length} points`
                                               : `${r.status}: ${r.message}`;
    draw();
    if (state.done) document.body.dataset.state = 'done';
  }
};

// ---- inputs -----------------------------------------------------------------------------------

const params = new URLSearchParams(location.search);
if (params.has('seed')) $('seed').value = params.get('seed');
if (params.has('particles')) $('particles').value = params.get('particles');
if (params.has('floor')) state.followEstimate = false;

function run(bundleBytes, logBytes, bundleName, logName) {
  const seed = Number($('seed').value), particles = Number($('particles').value);
  state.done = false;
  delete document.body.dataset.state;
  $('result').textContent = '';
  worker.postMessage({ type: 'run', bundle: bundleBytes, log: logBytes, bundleName, logName, seed, particles, cloudSize: 1500 },
                     [bundleBytes, logBytes]);
}

function updateRunButton() {
  $('run').disabled = !($('bundleFile').files.length && $('logFile').files.length);
}
$('bundleFile').onchange = updateRunButton;
$('logFile').onchange = updateRunButton;
$('run').onclick = async () => {
  const bundleFile = $('bundleFile').files[0], logFile = $('logFile').files[0];
  run(await bundleFile.arrayBuffer(), await logFile.arrayBuffer(), bundleFile.name, logFile.name);
};

async function fetchBytes(url) {
  const response = await fetch(url);
  if (!response.ok) throw new Error(`${url}: HTTP ${response.status}`);
  return response.arrayBuffer();
}

if (params.has('bundle') && params.has('log')) {
  Promise.all([fetchBytes(params.get('bundle')), fetchBytes(params.get('log'))])
    .then(([b, l]) => run(b, l, params.get('bundle'), params.get('log')))
    .catch((e) => { setStatus('Error: ' + e.message); document.body.dataset.state = 'error'; });
}
if (params.has('floor')) {
  const floor = Number(params.get('floor'));
  const wait = setInterval(() => { if (state.info) { clearInterval(wait); showFloor(floor); } }, 50);
}
draw();

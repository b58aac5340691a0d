// SPDX-License-Identifier: Apache-2.0
// The Web Worker that runs the runtime (floor_web.js + floor_web.wasm, built from web/wasm): opens
// the bundle, replays the log through the particle filter update by update and posts each
// estimate with a sample of the particle cloud to the page, then the error figures. Answers route
// requests on the same bundle. Messages: docs/web-viewer.md.
'use strict';

importScripts('floor_web.js');

let runtime = null;
let bundle = null;
const ready = createFloorWeb().then((m) => { runtime = m; });

function fail(message) {
  postMessage({ type: 'error', message });
}

function openBundle(bytes) {
  if (bundle) bundle.delete();
  bundle = new runtime.Bundle(new Uint8Array(bytes));
  if (!bundle.ok()) {
    const message = bundle.error();
    bundle.delete();
    bundle = null;
    throw new Error(message);
  }
  const info = JSON.parse(bundle.infoJson());
  const plans = info.floors.map((f) => JSON.parse(bundle.planJson(f.index)));
  postMessage({ type: 'map', info, plans });
}

function replay(logBytes, seed, particles, cloudSize) {
  const r = new runtime.Replay(bundle, new Uint8Array(logBytes), seed, particles);
  try {
    if (!r.ok()) throw new Error(r.error());
    postMessage({ type: 'truth', truth: JSON.parse(r.truthJson()), events: r.eventCount() });
    const started = performance.now();
    let batch = [];
    while (r.step()) {
      const estimate = JSON.parse(r.estimateJson());
      // slice(): the view points into the module's memory, which the next call reuses.
      const cloud = r.particles(cloudSize).slice();
      batch.push({ estimate, cloud });
      if (batch.length === 20) {
        postMessage({ type: 'updates', updates: batch, eventsRead: r.eventsRead() });
        batch = [];
      }
    }
    if (batch.length > 0) postMessage({ type: 'updates', updates: batch, eventsRead: r.eventsRead() });
    const seconds = (performance.now() - started) / 1000;
    postMessage({ type: 'done', evaluation: JSON.parse(r.evaluationJson()), seconds });
  } finally {
    r.delete();
  }
}

onmessage = async (event) => {
  await ready;
  const m = event.data;
  try {
    if (m.type === 'run') {
      // The module's messages say "the bundle: ..." and "the log: ...": name the files instead.
      const named = (e) => new Error(String(e.message || e).replace(/^the bundle: /, `${m.bundleName}: `)
                                                           .replace(/^the log: /, `${m.logName}: `));
      try {
        openBundle(m.bundle);
        replay(m.log, m.seed, m.particles, m.cloudSize);
      } catch (e) {
        throw named(e);
      }
    } else if (m.type === 'route') {
      if (!bundle) throw new Error('route: no bundle is open');
      postMessage({ type: 'route', id: m.id, route: JSON.parse(bundle.routeJson(m.from[0], m.from[1], m.from[2], m.to[0], m.to[1], m.to[2])) });
    }
  } catch (e) {
    fail(e.message || String(e));
  }
};

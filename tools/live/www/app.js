// The live page: Chart.js (Debian's libjs-chart.js) draws every plot and histogram; this
// file moves data between the WebSocket and the charts, builds the forms, and lays out and
// draws the graph (an SVG, below: no other library).
'use strict';
const token = new URLSearchParams(location.search).get('token') || '';
const $ = (id) => document.getElementById(id);
const el = (tag, attrs = {}, ...kids) => {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) (k in e && k !== 'list') ? (e[k] = v) : e.setAttribute(k, v);
  for (const k of kids) e.append(k);
  return e;
};
const palette = ['#1f77b4', '#d62728', '#2ca02c', '#ff7f0e', '#9467bd', '#8c564b', '#e377c2', '#17becf'];

// What the tests and the user's console can read: the last point plotted per signal,
// every event shown, every answer to a set or swap.
const pneuma = window.pneuma = { info: null, series: new Map(), events: [], answers: [], panels: [], frames: 0,
  dropped: 0, paused: false, last(name) { const s = this.series.get(name); return s && s.length ? s[s.length - 1] : null; } };

let ws = null, tickS = 1e-3, nextId = 1, sub = 0;

function connect() {
  ws = new WebSocket(`ws://${location.host}/ws?token=${encodeURIComponent(token)}`);
  ws.onmessage = (m) => onMessage(JSON.parse(m.data));
  ws.onclose = () => { $('status').textContent = 'disconnected (the run has ended or the server refused)'; };
}

function onMessage(m) {
  if (m.type === 'info') return onInfo(m);
  if (m.type === 'answer') return onAnswer(m);
  if (m.type === 'error') { $('answer').textContent = 'error: ' + m.error; return; }
  if (m.type !== 'frame') return;
  ++pneuma.frames;
  pneuma.dropped = m.dropped;
  if (m.rows) addRows(m.rows);
  if (m.events) m.events.forEach(addEvent);
  if (m.timing) showTiming(m.timing);
  if (m.status) $('status').textContent = `tick ${m.status.tick}  clients ${m.status.clients}  ` +
    `frames dropped here ${m.dropped}, all ${m.status.frames_dropped_all}`;
  schedule();
}

function onInfo(info) {
  pneuma.info = info;
  tickS = info.tick_s;
  $('mode').textContent = info.mode === 'view' ? 'view of ' + info.log : 'live run';
  $('graphfile').textContent = info.graph || '';
  if (info.mode === 'view') $('window').value = '0';
  $('fig-exec').textContent = info.mode === 'view' ? 'a recorded log has no timing' : 'timing: with --pace or --realtime';
  drawGraph(info.blocks);
  buildParams(info.blocks, info.control);
  buildSwap(info.blocks, info.types, info.control);
  if (!pneuma.panels.length) for (const signals of firstPlots(info)) addPanel(signals);
  subscribe();
}

// The plots the page opens on: the signals the graph's log section names, then its roles'
// (each as the columns of this run or log that hold it), or, when the graph names none,
// every column. Real values first: flags and counts (bool, int64) only when there is
// nothing else. Grouped by unit, in the order named, so that a reference shares a plot
// with what measures it (plan.theta beside angle.theta); without the graph's outputs (a
// log viewed alone) a port is its own group. At most three plots of at most eight signals,
// whole ports while they fit.
function firstPlots(info) {
  const cols = new Set(info.columns || []), port = (c) => c.replace(/\[\d+\]$/, '');
  const outs = new Map();
  for (const b of info.blocks || []) for (const o of b.outputs || []) outs.set(`${b.name}.${o.name}`, o);
  const named = [...(info.log_signals || []), ...(info.roles || []).flatMap((r) => r.columns || [])].filter((c) => cols.has(c));
  const pool = [...new Set(named.length ? named : info.columns || [])];
  const real = (c) => { const o = outs.get(port(c)); return !o || o.type.startsWith('double'); };
  const use = pool.some(real) ? pool.filter(real) : pool;
  const groups = new Map();
  for (const c of use) {
    const o = outs.get(port(c)), key = o ? `unit ${o.unit}` : `port ${port(c)}`;
    if (!groups.has(key)) groups.set(key, []);
    groups.get(key).push(c);
  }
  return [...groups.values()].slice(0, 3).map((g) => {
    const ports = [];
    for (const c of g) {
      if (!ports.length || port(ports[ports.length - 1][0]) !== port(c)) ports.push([]);
      ports[ports.length - 1].push(c);
    }
    const signals = [];
    for (const p of ports) if (signals.length + p.length <= 8) signals.push(...p);
    return signals.length ? signals : g.slice(0, 8);
  });
}

// ---- plots -----------------------------------------------------------------------
function subscribe() {
  const want = [...new Set(pneuma.panels.flatMap((p) => p.signals))];
  pneuma.series = new Map(want.map((n) => [n, []]));  // the server sends the rows it still has again
  for (const p of pneuma.panels) p.bind();
  ++sub;  // rows of an earlier subscription still on their way are left out
  if (ws && ws.readyState === 1) ws.send(JSON.stringify({ op: 'subscribe', signals: want, sub }));
}

function addRows(rows) {
  if (rows.sub !== sub) return;
  const keep = Number($('window').value) || 0;
  rows.signals.forEach((name, c) => {
    const s = pneuma.series.get(name);
    if (!s) return;
    const v = rows.v[c];
    for (let i = 0; i < rows.tick.length; ++i) s.push({ x: rows.tick[i] * tickS, tick: rows.tick[i], y: v[i] });
    if (pneuma.info.mode !== 'view' && s.length) {  // bounded: a minute, or the window when longer
      const from = s[s.length - 1].x - Math.max(60, keep);
      let cut = 0;
      while (cut < s.length && s[cut].x < from) ++cut;
      if (cut) s.splice(0, cut);
    }
  });
}

let pending = false;
function schedule() {
  if (pending || pneuma.paused) return;
  pending = true;
  requestAnimationFrame(() => { pending = false; pneuma.panels.forEach((p) => p.draw()); });
}

function addPanel(signals = []) {
  const p = { signals: [...signals] };
  const box = el('div', { className: 'panel' });
  const pick = el('select', {}, el('option', { value: '' }, 'add a signal…'));
  for (const c of pneuma.info.columns) pick.append(el('option', { value: c }, c));
  const chips = el('span');
  const ymin = el('input', { className: 'range', placeholder: 'y min' });
  const ymax = el('input', { className: 'range', placeholder: 'y max' });
  const close = el('button', {}, 'remove panel');
  const canvas = el('canvas');
  box.append(el('div', { className: 'bar' }, pick, chips, ymin, ymax, close), el('div', { className: 'plot' }, canvas));
  $('panels').append(box);
  p.chart = new Chart(canvas, {
    type: 'line',
    data: { datasets: [] },
    options: { animation: false, parsing: false, normalized: true, responsive: true, maintainAspectRatio: false,
      elements: { point: { radius: 0 }, line: { borderWidth: 1.5 } },
      scales: { x: { type: 'linear', title: { display: true, text: 't [s]' } }, y: {} } },
  });
  p.bind = () => {
    chips.replaceChildren(...p.signals.map((n, i) => el('span', { className: 'chip' }, n,
      el('button', { title: 'remove', onclick: () => { p.signals.splice(i, 1); subscribe(); } }, '×'))));
    p.chart.data.datasets = p.signals.map((n, i) => ({ label: n, data: pneuma.series.get(n) || [],
      borderColor: palette[i % palette.length], backgroundColor: palette[i % palette.length] }));
    p.chart.update();
  };
  p.draw = () => {
    const xs = p.chart.options.scales.x, ys = p.chart.options.scales.y;
    const win = Number($('window').value) || 0;
    let last = -Infinity;
    for (const d of p.chart.data.datasets) if (d.data.length) last = Math.max(last, d.data[d.data.length - 1].x);
    xs.min = win && last > -Infinity ? last - win : undefined;
    xs.max = win && last > -Infinity ? last : undefined;
    ys.min = ymin.value === '' ? undefined : Number(ymin.value);
    ys.max = ymax.value === '' ? undefined : Number(ymax.value);
    p.chart.update('none');
  };
  pick.onchange = () => {
    if (pick.value && !p.signals.includes(pick.value) && p.signals.length < 8) p.signals.push(pick.value);
    pick.value = '';
    subscribe();
  };
  ymin.onchange = ymax.onchange = () => p.draw();
  close.onclick = () => { p.chart.destroy(); box.remove(); pneuma.panels.splice(pneuma.panels.indexOf(p), 1); subscribe(); };
  pneuma.panels.push(p);
  return p;
}

$('addpanel').onclick = () => { addPanel(); subscribe(); };
$('window').onchange = () => pneuma.panels.forEach((p) => p.draw());
$('pause').onclick = () => {
  pneuma.paused = !pneuma.paused;
  $('pause').textContent = pneuma.paused ? 'resume' : 'pause';
  // paused: the charts keep a copy of what they showed, the data goes on arriving
  for (const p of pneuma.panels) for (const d of p.chart.data.datasets) d.data = pneuma.paused ? d.data.slice() : (pneuma.series.get(d.label) || []);
  if (!pneuma.paused) schedule();
};

// ---- timing and events -----------------------------------------------------------
const hists = {};
function showTiming(t) {
  for (const [key, title] of [['exec', 'tick execution'], ['wake', 'wake-up latency']]) {
    const h = t[key];
    if (!hists[key]) {
      const labels = t.edges_us.map((e) => (e < 1 ? e.toFixed(2) : e < 100 ? e.toPrecision(2) : e.toFixed(0)));
      hists[key] = new Chart($('hist-' + key), { type: 'bar', data: { labels, datasets: [{ label: title + ' [µs, bin start]', data: [] }] },
        options: { animation: false, responsive: true, maintainAspectRatio: false, scales: { y: { type: 'logarithmic' } } } });
    }
    hists[key].data.datasets[0].data = h.bins.map((n) => n || null);
    hists[key].update('none');
    $('fig-' + key).textContent = `${title}: median ${h.median_us} µs, p99 ${h.p99_us} µs, max ${h.max_us} µs (n = ${h.count})`;
  }
}

function addEvent(e) {
  pneuma.events.push(e);
  $('events').tBodies[0].append(el('tr', {}, el('td', {}, String(e.t)), el('td', {}, String(e.tick)),
    el('td', {}, e.event), el('td', {}, e.block), el('td', {}, e.detail)));
}

// ---- graph -----------------------------------------------------------------------
// A layered drawing (Sugiyama's method), sources at the top:
//  1. cycles: a wire from a block later in the schedule (or from the block itself) to an
//     earlier one is a loop closed through state; it is reversed for the layering and
//     drawn dashed with its arrow upwards, a back wire;
//  2. layers: the longest path from the sources, then a block with more wires out than in
//     moves down to just above its first reader (shorter wires);
//  3. a wire across several layers passes through a dummy node in each layer between, so
//     that it runs in a lane between boxes, never through one;
//  4. order within the layers: barycenter sweeps down and up, each followed by swaps of
//     neighbours while they remove crossings; the order with the fewest crossings is kept;
//  5. x: segments that cross no other made vertical (a long wire's lane first), then the
//     columns so formed moved to their other neighbours' weighted mean within the room
//     the layers' spacing leaves them;
//  6. the SVG's viewBox is the drawing's box; it is as wide as its column, never wider than
//     its natural size, and as tall as that width makes it.
const GRAPH = { font: '11px sans-serif', bold: 'bold 11px sans-serif', boxH: 34, gapY: 38, margin: 8, loop: 14,
  sep: { node: 18, dummy: 10, dummies: 8 } };

function textWidth(text, font) {
  const c = textWidth.ctx || (textWidth.ctx = document.createElement('canvas').getContext('2d'));
  c.font = font;
  return c.measureText(text).width;
}

const blockTitle = (b) => `${b.order + 1}. ${b.name}`;
const blockSubtitle = (b) => b.type + (b.period_s !== tickS ? ` /${+(b.period_s * 1e3).toPrecision(6)} ms` : '');

// Positions for `blocks` (the info's, in schedule order): {width, height, nodes, wires,
// crossings}; a node is {block, x, y, w, h} (x, y its top left corner), a wire {from, to,
// ports, back, d} (d: the SVG path, drawn from the upper end to the lower one).
function layoutGraph(blocks, measure = textWidth) {
  const G = GRAPH, N = blocks.length, index = new Map(blocks.map((b, i) => [b.name, i]));
  const byOrder = [...blocks.keys()].sort((x, y) => (blocks[x].order ?? x) - (blocks[y].order ?? y) || x - y);
  const rank = new Array(N);
  byOrder.forEach((n, i) => { rank[n] = i; });

  // 1. one wire per (source, reader), carrying its ports; back wires reversed
  const wires = new Map();
  blocks.forEach((b, v) => {
    for (const i of b.inputs || []) {
      if (!i.from || !index.has(i.from)) continue;
      const u = index.get(i.from), key = `${u} ${v}`;
      if (!wires.has(key)) wires.set(key, { u, v, ports: [], back: rank[u] >= rank[v] });
      wires.get(key).ports.push(`${i.source || i.from} → ${b.name}.${i.name}`);
    }
  });
  const edges = [], loops = [];
  for (const w of wires.values()) {
    if (w.u === w.v) { loops.push(w); continue; }
    [w.a, w.b] = w.back ? [w.v, w.u] : [w.u, w.v];  // a above b
    w.id = edges.length;
    edges.push(w);
  }

  // 2. layers
  const up = blocks.map(() => []), down = blocks.map(() => []);
  for (const e of edges) { down[e.a].push(e); up[e.b].push(e); }
  const layer = new Array(N).fill(0);
  for (const n of byOrder) for (const e of up[n]) layer[n] = Math.max(layer[n], layer[e.a] + 1);
  for (const n of [...byOrder].reverse()) {
    if (down[n].length <= up[n].length) continue;
    const above = Math.min(...down[n].map((e) => layer[e.b])) - 1;
    if (above > layer[n]) layer[n] = above;
  }
  const L = N ? Math.max(...layer) + 1 : 0;

  // 3. nodes: the blocks, then a dummy per layer a wire crosses
  const hasLoop = new Set(loops.map((w) => w.u));
  const nodes = blocks.map((b, i) => {
    const w = Math.max(56, measure(blockTitle(b), G.bold), measure(blockSubtitle(b), G.font)) + 12;
    return { id: i, block: b, layer: layer[i], dummy: false, w, room: w + (hasLoop.has(i) ? G.loop : 0) };
  });
  for (const e of edges) {
    e.chain = [e.a];
    for (let l = layer[e.a] + 1; l < layer[e.b]; ++l) {
      nodes.push({ id: nodes.length, layer: l, dummy: true, room: 0 });
      e.chain.push(nodes.length - 1);
    }
    e.chain.push(e.b);
  }
  const ups = nodes.map(() => []), downs = nodes.map(() => []);
  for (const e of edges) for (let k = 0; k + 1 < e.chain.length; ++k) {
    downs[e.chain[k]].push(e.chain[k + 1]);
    ups[e.chain[k + 1]].push(e.chain[k]);
  }

  // 4. order: depth first from the sources in schedule order, then sweeps
  const layers = Array.from({ length: L }, () => []), seen = new Set();
  const visit = (n) => {
    if (seen.has(n)) return;
    seen.add(n);
    layers[nodes[n].layer].push(n);
    for (const m of downs[n]) visit(m);
  };
  for (const n of byOrder) visit(n);
  const pos = new Array(nodes.length);
  const number = () => layers.forEach((ly) => ly.forEach((n, i) => { pos[n] = i; }));
  number();
  const crossings = () => {
    let c = 0;
    for (let l = 0; l + 1 < L; ++l) {
      const segs = [];
      for (const n of layers[l]) for (const m of downs[n]) segs.push([pos[n], pos[m]]);
      for (let i = 0; i < segs.length; ++i) for (let j = i + 1; j < segs.length; ++j)
        if ((segs[i][0] - segs[j][0]) * (segs[i][1] - segs[j][1]) < 0) ++c;
    }
    return c;
  };
  const barycenter = (l, nb) => {
    const key = new Map(layers[l].map((n) => [n, nb[n].length ? nb[n].reduce((s, m) => s + pos[m], 0) / nb[n].length : pos[n]]));
    layers[l].sort((x, y) => key.get(x) - key.get(y) || pos[x] - pos[y]);
    layers[l].forEach((n, i) => { pos[n] = i; });
  };
  const pairCross = (x, y, nb) => {  // crossings of x's and y's wires to one side, x left of y
    let c = 0;
    for (const p of nb[x]) for (const q of nb[y]) if (pos[p] > pos[q]) ++c;
    return c;
  };
  const transpose = () => {
    for (let round = 0, better = true; better && round < 20; ++round) {
      better = false;
      for (const ly of layers) for (let i = 0; i + 1 < ly.length; ++i) {
        const x = ly[i], y = ly[i + 1];
        if (pairCross(y, x, ups) + pairCross(y, x, downs) < pairCross(x, y, ups) + pairCross(x, y, downs)) {
          ly[i] = y; ly[i + 1] = x; pos[y] = i; pos[x] = i + 1; better = true;
        }
      }
    }
  };
  transpose();
  let best = layers.map((ly) => [...ly]), fewest = crossings();
  for (let it = 0; it < 24 && fewest > 0; ++it) {
    if (it % 2 === 0) for (let l = 1; l < L; ++l) barycenter(l, ups);
    else for (let l = L - 2; l >= 0; --l) barycenter(l, downs);
    transpose();
    const c = crossings();
    if (c < fewest) { fewest = c; best = layers.map((ly) => [...ly]); }
  }
  best.forEach((ly, l) => { layers[l] = ly; });
  number();

  // 5. x of each node's centre (of its room: its box and, with a loop, the loop's lane).
  // Wire segments between neighbouring layers are aligned, made vertical, where they do
  // not cross one aligned before them: dummy to dummy first (a long wire runs straight
  // between its bends at its ends), then box to box, each by how near its ends are to the
  // median of the other end's neighbours. Aligned nodes are a column that moves as one;
  // the columns are packed to the left under the spacing of the layers' neighbours, then
  // moved in turn, sweeping right and left, to their other neighbours' weighted mean (1
  // between boxes, 2 from a box to a dummy, 8 between dummies) within their room.
  const gap = (x, y) => (nodes[x].room + nodes[y].room) / 2 +
    (nodes[x].dummy && nodes[y].dummy ? G.sep.dummies : nodes[x].dummy || nodes[y].dummy ? G.sep.dummy : G.sep.node);
  const X = new Array(nodes.length);
  const above = new Array(nodes.length).fill(-1), below = new Array(nodes.length).fill(-1);
  const median = (list) => {
    const s = list.map((m) => pos[m]).sort((p, q) => p - q);
    return s.length ? (s[(s.length - 1) >> 1] + s[s.length >> 1]) / 2 : 0;
  };
  const segments = [];
  for (const n of nodes) for (const m of downs[n.id])
    segments.push({ u: n.id, v: m, kind: (n.dummy ? 0 : 1) + (nodes[m].dummy ? 0 : 1),
      off: Math.abs(pos[n.id] - median(ups[m])) + Math.abs(pos[m] - median(downs[n.id])) });
  segments.sort((p, q) => p.kind - q.kind || p.off - q.off || nodes[p.u].layer - nodes[q.u].layer || pos[p.u] - pos[q.u]);
  const straight = Array.from({ length: L }, () => []);
  for (const { u, v, kind } of segments) {
    if (kind === 1 || below[u] >= 0 || above[v] >= 0) continue;
    const l = nodes[u].layer;
    if (straight[l].some(([p, q]) => (pos[p] - pos[u]) * (pos[q] - pos[v]) < 0)) continue;
    straight[l].push([u, v]);
    below[u] = v;
    above[v] = u;
  }
  const column = new Array(nodes.length), columns = [];
  for (const n of nodes) if (above[n.id] < 0) {
    const members = [];
    for (let m = n.id; m >= 0; m = below[m]) { column[m] = columns.length; members.push(m); }
    columns.push(members);
  }
  const leftOf = new Map(), rightOf = new Map();
  for (const ly of layers) for (let i = 1; i < ly.length; ++i) { leftOf.set(ly[i], ly[i - 1]); rightOf.set(ly[i - 1], ly[i]); }
  const cx = new Array(columns.length).fill(0), after = columns.map(() => []), before = columns.map(() => 0);
  for (const [n, l] of leftOf) { after[column[l]].push([column[n], gap(l, n)]); ++before[column[n]]; }
  const ready = columns.map((_, c) => c).filter((c) => !before[c]);
  let packed = 0;
  while (ready.length) {
    const c = ready.pop();
    ++packed;
    for (const [d, g] of after[c]) {
      cx[d] = Math.max(cx[d], cx[c] + g);
      if (!--before[d]) ready.push(d);
    }
  }
  if (packed === columns.length) {
    const pull = (n, m) => (nodes[n].dummy ? nodes[m].dummy ? 8 : 2 : nodes[m].dummy ? 2 : 1);
    const byX = columns.map((_, c) => c);
    for (let it = 0; it < 60; ++it) {
      byX.sort((p, q) => (it % 2 ? cx[q] - cx[p] : cx[p] - cx[q]));
      for (const c of byX) {
        let lo = -Infinity, hi = Infinity, sum = 0, weight = 0;
        for (const m of columns[c]) {
          if (leftOf.has(m)) lo = Math.max(lo, cx[column[leftOf.get(m)]] + gap(leftOf.get(m), m));
          if (rightOf.has(m)) hi = Math.min(hi, cx[column[rightOf.get(m)]] - gap(m, rightOf.get(m)));
          for (const k of [...ups[m], ...downs[m]]) if (column[k] !== c) { sum += pull(m, k) * cx[column[k]]; weight += pull(m, k); }
        }
        if (weight) cx[c] = Math.min(hi, Math.max(lo, sum / weight));
      }
    }
    for (const n of nodes) X[n.id] = cx[column[n.id]];
  } else {  // (the alignment keeps the columns in order; should it not: each layer packed)
    for (const ly of layers) ly.forEach((n, i) => { X[n] = i ? X[ly[i - 1]] + gap(ly[i - 1], n) : nodes[n].room / 2; });
  }
  const left = Math.min(...nodes.map((n) => X[n.id] - n.room / 2)), right = Math.max(...nodes.map((n) => X[n.id] + n.room / 2));
  const dx = G.margin - left, top = (l) => G.margin + l * (G.boxH + G.gapY);
  for (const n of nodes) {
    X[n.id] += dx;
    n.x = X[n.id] - n.room / 2;
    n.y = top(n.layer);
  }

  // wires: where they leave a box's bottom and enter a box's top, spread in the order of
  // their other ends; between layers a curve, through a dummy's layer a straight lane
  const ends = new Map();  // `${node} ${side}` → [[wire, k, other x]]
  const spread = (n, side, e, k, otherX) => {
    const key = `${n} ${side}`;
    if (!ends.has(key)) ends.set(key, []);
    ends.get(key).push([e, k, otherX]);
  };
  for (const e of edges) {
    spread(e.a, 'bottom', e, 0, X[e.chain[1]]);
    spread(e.b, 'top', e, e.chain.length - 1, X[e.chain[e.chain.length - 2]]);
  }
  const at = new Map();
  for (const [key, list] of ends) {
    const n = nodes[Number(key.split(' ')[0])], m = list.length;
    list.sort((p, q) => p[2] - q[2]);
    const step = m > 1 ? Math.min(14, (n.w - 16) / (m - 1)) : 0;
    list.forEach(([e, k], i) => at.set(`${e.id} ${k}`, n.x + n.w / 2 + (i - (m - 1) / 2) * step));
  }
  const out = [];
  for (const e of edges) {
    const xs = e.chain.map((n, k) => (nodes[n].dummy ? X[n] : at.get(`${e.id} ${k}`)));
    let y = top(layer[e.a]) + G.boxH;
    const d = [`M${xs[0].toFixed(1)},${y}`];
    for (let k = 1; k < xs.length; ++k) {
      const yt = top(nodes[e.chain[k]].layer), h = (yt - y) / 2;
      d.push(`C${xs[k - 1].toFixed(1)},${y + h} ${xs[k].toFixed(1)},${yt - h} ${xs[k].toFixed(1)},${yt}`);
      y = yt;
      if (k + 1 < xs.length) { y += G.boxH; d.push(`L${xs[k].toFixed(1)},${y}`); }
    }
    out.push({ from: blocks[e.u].name, to: blocks[e.v].name, ports: e.ports, back: e.back, d: d.join(' ') });
  }
  for (const w of loops) {  // a block reading itself: a loop in the lane at its box's right
    const n = nodes[w.u], r = n.x + n.w, y0 = n.y + 8, y1 = n.y + G.boxH - 8;
    out.push({ from: blocks[w.u].name, to: blocks[w.u].name, ports: w.ports, back: true, loop: true,
      d: `M${r},${y1} C${r + G.loop},${y1} ${r + G.loop},${y0} ${r},${y0}` });
  }
  const real = nodes.filter((n) => !n.dummy).map((n) => ({ block: n.block, x: n.x, y: n.y, w: n.w, h: G.boxH }));
  return { width: right - left + 2 * G.margin, height: L ? top(L - 1) + G.boxH + G.margin : 0, nodes: real, wires: out,
    crossings: fewest, layers: L };
}

function drawGraph(blocks) {
  if (!blocks.length) return $('graph').replaceChildren('no graph (pneuma view LOG --graph GRAPH shows it)');
  const ns = 'http://www.w3.org/2000/svg', g = layoutGraph(blocks);
  pneuma.graph = g;
  const make = (tag, attrs, ...kids) => {
    const e = document.createElementNS(ns, tag);
    for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
    for (const k of kids) e.append(k);
    return e;
  };
  const W = Math.ceil(g.width), H = Math.ceil(g.height);
  const svg = make('svg', { viewBox: `0 0 ${W} ${H}`, role: 'img', 'aria-label': 'the graph, in layers' });
  svg.style.cssText = `display: block; margin: 0 auto; width: 100%; max-width: ${W}px; height: auto`;
  const arrow = (id, color) => make('marker', { id, viewBox: '0 0 10 10', refX: 9, refY: 5, markerWidth: 7, markerHeight: 7,
    orient: 'auto-start-reverse', markerUnits: 'userSpaceOnUse' }, make('path', { d: 'M0,1 L10,5 L0,9 z', fill: color }));
  svg.append(make('defs', {}, arrow('arrow', '#889'), arrow('arrow-back', '#c66')));
  for (const w of g.wires) {
    const attrs = { d: w.d, fill: 'none', class: w.back ? 'wire back' : 'wire', stroke: w.back ? '#c66' : '#889' };
    if (w.back) Object.assign(attrs, { 'stroke-dasharray': '4 3', [w.loop ? 'marker-end' : 'marker-start']: 'url(#arrow-back)' });
    else attrs['marker-end'] = 'url(#arrow)';
    svg.append(make('path', attrs, make('title', {}, w.ports.join('\n') + (w.back ? '\n(read a tick later: a loop through state)' : ''))));
  }
  for (const n of g.nodes) {
    const b = n.block;
    const ports = [...(b.inputs || []).map((i) => `in  ${i.name} ← ${i.source}`), ...(b.outputs || []).map((o) => `out ${o.name} ${o.type} ${o.unit}`)];
    const box = make('g', { class: 'node', 'data-block': b.name },
      make('title', {}, `${b.name}: ${b.type}\n${ports.join('\n')}`),
      make('rect', { x: n.x, y: n.y, width: n.w, height: n.h, rx: 5, fill: '#f4f7fb', stroke: '#557' }),
      make('text', { x: n.x + 6, y: n.y + 14, class: 'title' }, blockTitle(b)),
      make('text', { x: n.x + 6, y: n.y + 28, fill: '#667' }, blockSubtitle(b)));
    svg.append(box);
  }
  $('graph').replaceChildren(svg);
}

// ---- parameters and swap ---------------------------------------------------------
function request(msg) {
  msg.id = nextId++;
  $('answer').textContent = 'sent…';
  ws.send(JSON.stringify(msg));
  return msg.id;
}
function onAnswer(a) {
  pneuma.answers.push(a);
  $('answer').className = a.ok ? 'ok' : 'bad';
  $('answer').textContent = a.ok ? `${a.op}: made at tick ${a.tick} (asked at tick ${a.requested_tick})\n` +
    a.changes.map((c) => `${c.block}: ${c.from} → ${c.to} ${JSON.stringify(c.params)}`).join('\n') : 'refused: ' + a.error;
  if (a.ok) for (const c of a.changes) for (const [k, v] of Object.entries(c.params)) {
    const input = document.querySelector(`input[data-block="${c.block}"][data-param="${k}"]`);
    if (input) input.dataset.value = input.value = typeof v === 'string' ? v : JSON.stringify(v);
  }
}

function buildParams(blocks, control) {
  $('control-note').textContent = control ? '' : pneuma.info.mode === 'view' ? '(a recorded log: read only)'
    : '(read only: start the run with --live-control to change them)';
  $('params').replaceChildren(...blocks.filter((b) => b.params.length).map((b) => {
    const rows = b.params.flatMap((p) => {  // the range and the doc on a line below: a narrow column holds them
      const input = el('input', { value: p.value, placeholder: p.default, disabled: !control });
      input.dataset.block = b.name; input.dataset.param = p.name; input.dataset.value = p.value;
      const about = el('td', { className: 'doc', colSpan: 3 }, p.doc);
      if (p.range) about.prepend(el('span', { className: 'range' }, p.range), ' ');
      return [el('tr', { className: 'param' }, el('td', {}, p.name), el('td', {}, input), el('td', { className: 'unit' }, p.unit)),
        el('tr', { className: 'about' }, about)];
    });
    const apply = el('button', { disabled: !control }, 'set');
    apply.dataset.block = b.name;
    apply.onclick = () => {
      const params = {};
      for (const i of document.querySelectorAll(`input[data-block="${b.name}"]`))
        if (i.value !== i.dataset.value && i.value !== '') params[i.dataset.param] = i.value;
      if (Object.keys(params).length) request({ op: 'set', blocks: { [b.name]: params } });
    };
    return el('div', { className: 'block' }, el('b', {}, `${b.order + 1}. ${b.name}`), ` ${b.type} `, apply, el('table', {}, ...rows));
  }));
}

function buildSwap(blocks, types, control) {
  $('swap-block').replaceChildren(...blocks.map((b) => el('option', { value: b.name }, b.name)));
  $('swap-type').replaceChildren(...types.map((t) => el('option', { value: t.type }, t.type)));
  const showDoc = () => {
    const t = types.find((x) => x.type === $('swap-type').value);
    $('swap-doc').replaceChildren(t ? el('table', {}, ...t.params.map((p) => el('tr', {}, el('td', {}, p.name),
      el('td', { className: 'unit' }, p.unit), el('td', { className: 'range' }, p.range),
      el('td', { className: 'doc' }, `default ${p.default}`)))) : '');
  };
  $('swap-block').onchange = () => {
    const b = blocks.find((x) => x.name === $('swap-block').value);
    if (b) { $('swap-type').value = b.type; showDoc(); }
  };
  $('swap-type').onchange = showDoc;
  $('swap-block').onchange();
  $('swap-go').disabled = !control;
  $('swap').onsubmit = (ev) => {
    ev.preventDefault();
    const params = {};
    for (const line of $('swap-params').value.split('\n')) {
      const c = line.indexOf(':');
      if (c > 0) params[line.slice(0, c).trim()] = line.slice(c + 1).trim();
    }
    request({ op: 'swap', block: $('swap-block').value, type: $('swap-type').value, params });
  };
}

connect();

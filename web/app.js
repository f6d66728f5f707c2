// QGolog explorer: the page talks to the JSON API under /api/ (docs/WEB.md).
// No build step, no libraries.
'use strict';

const QUALITY_COLOURS = ['#9e9e9e', '#4e79a7', '#f28e2b', '#59a14f', '#b07aa1',
                         '#76b7b2', '#edc948', '#ff9da7', '#9c755f', '#e15759'];

const PRESETS = {
  table3: { initial: [7, 2, 0, 11, 6], goal: 'S,S,M,M,S' },
  table4: { initial: [12, 8, 4, 9, 0], goal: 'M,M,L,M,S' },
  table5: { initial: [5, 3, 0, 7, 10], goal: 'L,Z,S,S,L' },
};

const state = {
  scales: [],     // from /api/scales
  result: null,   // the last solve result
  step: 0,
  focus: null,    // path text of the expanded tree node
  treeSvg: null,  // the markup of the tree shown
};

// Only the latest request of a kind may update the page: starting one
// aborts the one before (a late answer, even an error, is dropped).
const pending = {};
function freshSignal(kind) {
  if (pending[kind]) pending[kind].abort();
  const c = new AbortController();
  pending[kind] = c;
  return c;
}
function isLatest(kind, c) { return pending[kind] === c; }
const aborted = (e) => e && e.name === 'AbortError';

const $ = (id) => document.getElementById(id);
const SVG_NS = 'http://www.w3.org/2000/svg';

function svgEl(name, attrs, text) {
  const e = document.createElementNS(SVG_NS, name);
  for (const [k, v] of Object.entries(attrs || {})) e.setAttribute(k, v);
  if (text !== undefined) e.textContent = text;
  return e;
}

function el(name, attrs, ...children) {
  const e = document.createElement(name);
  for (const [k, v] of Object.entries(attrs || {})) {
    if (k === 'class') e.className = v;
    else if (k.startsWith('data-')) e.setAttribute(k, v);
    else e[k] = v;
  }
  for (const c of children) {
    if (c === null || c === undefined) continue;
    e.append(typeof c === 'string' || typeof c === 'number' ? String(c) : c);
  }
  return e;
}

const cap = (q) => q.charAt(0).toUpperCase() + q.slice(1);
const fmt = (d) => (d === 0 ? '' : String(Math.round(d * 1000) / 1000));

function currentScale() {
  const name = $('scale').value;
  return state.scales.find((s) => s.name === name) || state.scales[0];
}

function qualityNames(scale) { return scale.qualities.map((q) => q.name); }

function qualityColour(scale, q) {
  const i = qualityNames(scale).indexOf(q);
  return QUALITY_COLOURS[(i < 0 ? 0 : i) % QUALITY_COLOURS.length];
}

function countQuality(scale, c) {
  const q = scale.qualities.find((x) => c >= x.min && c <= x.max);
  return q ? q.name : null;
}

function topCount(scale) { return scale.qualities[scale.qualities.length - 1].max; }

function parseCounts(text) {
  return text.split(',').map((s) => s.trim()).filter((s) => s !== '')
    .map((s) => (/^\d+$/.test(s) ? Number(s) : s));
}

// The server's checks of the scenario (qgolog_blocks_scenario), with its
// wording, so that a bad input gets one message before any request.
// Returns null when the input is fine.
function scenarioProblem(scale) {
  const raw = $('initial').value.split(',').map((s) => s.trim());
  if (raw.length === 1 && raw[0] === '') return 'the initial is missing.';
  const top = topCount(scale);
  for (const s of raw) {
    if (s === '') return 'initial: a count is empty; write counts as digits separated by commas, e.g. 7,2,0,11,6.';
    if (!/^\d+$/.test(s)) return `initial: "${s}" is not a count (a non-negative integer).`;
    if (s.replace(/^0+(?=\d)/, '').length > 15 || Number(s) > top) {
      return `initial: count ${s} is above the top of the scale (${top}).`;
    }
  }
  const goal = parseGoal($('goal').value);
  if (goal.length === 0) return 'the goal is missing.';
  const names = qualityNames(scale);
  for (const g of goal) {
    const a = g.toLowerCase();
    const ok = names.includes(a) || (a.length === 1 && names.filter((n) => n[0] === a).length === 1);
    if (!ok) return `Unknown quality "${g}" (the scale has: ${names.join(', ')}).`;
  }
  if (goal.length !== raw.length) {
    return `the goal has ${goal.length} columns but the initial configuration has ${raw.length}.`;
  }
  return null;
}

// Counts to draw: numbers (a count above the scale too, drawn
// compressed), and null for a piece that is no count.
function drawableCounts() {
  return countTexts().map((s) => (/^\d+$/.test(s) ? Number(s) : null));
}

function countTexts() {
  return $('initial').value.split(',').map((s) => s.trim()).filter((s) => s !== '')
    .map((s) => (/^\d+$/.test(s) ? s.replace(/^0+(?=\d)/, '') : s));
}

function parseGoal(text) {
  return text.split(',').map((s) => s.trim()).filter((s) => s !== '');
}

function showError(message) {
  const box = $('error');
  if (message) {
    box.textContent = message;
    box.hidden = false;
  } else {
    box.textContent = '';
    box.hidden = true;
  }
}

async function api(path, options) {
  const response = await fetch(path, options || {});
  const type = response.headers.get('content-type') || '';
  const body = type.includes('json') ? await response.json() : await response.text();
  if (!response.ok) {
    const msg = body && body.error ? body.error : `HTTP ${response.status}`;
    throw new Error(msg);
  }
  return body;
}

// ---------------------------------------------------------------- the world

// The columns at one step: true counts as stacks of blocks and, beside each,
// the robot's degrees of belief as bars (one per quality).
function drawWorld() {
  const scale = currentScale();
  const names = qualityNames(scale);
  let counts; let degrees; let believed; let action = null; let failed = false;
  let goal = null; let achieved = null; let labels = null;
  const r = state.result;
  if (r && r.trace) {
    const s = r.trace[state.step];
    counts = s.counts; degrees = s.degrees; believed = s.believed;
    action = s.action; failed = s.failed; goal = r.goal;
    if (state.step === r.trace.length - 1) achieved = r.achieved;
  } else {
    counts = drawableCounts();
    labels = countTexts();
    believed = counts.map((c) => (c === null ? null : countQuality(scale, c)));
    degrees = believed.map((q) => Object.fromEntries(names.map((n) => [n, n === q ? 1 : 0])));
  }
  // At most MAX_BLOCKS blocks are drawn one by one; a taller column is
  // drawn compressed (a solid stack with a break) with its count written.
  const MAX_BLOCKS = 24;
  const top = Math.min(MAX_BLOCKS, Math.max(topCount(scale), ...counts.map((c) => Math.min(c || 0, MAX_BLOCKS))));
  const block = Math.max(10, Math.min(22, Math.floor(300 / top)));
  const barW = Math.max(8, Math.min(14, Math.floor(64 / names.length)));
  const colW = 26 + 8 + names.length * (barW + 2) + 30;
  const left = 20;
  const tableY = 40 + top * block + 6;
  const width = left + counts.length * colW + 10;
  const height = tableY + 78;
  const svg = svgEl('svg', { viewBox: `0 0 ${width} ${height}`, style: `max-width:${Math.round(width * 1.5)}px`,
                            class: 'world-svg', role: 'img',
                            'aria-label': 'columns of blocks and belief degrees' });
  svg.append(svgEl('rect', { x: 8, y: tableY, width: width - 16, height: 6,
                             fill: '#8d6e63', rx: 2 }));
  counts.forEach((count, i) => {
    const x = left + i * colW;
    const g = svgEl('g', { class: 'column', 'data-column': i + 1 });
    const q = believed[i];
    const isFrom = action && action[0] === i + 1;
    const isTo = action && action[1] === i + 1;
    if (isFrom || isTo) {
      g.append(svgEl('rect', { x: x - 5, y: 30, width: colW - 14, height: tableY - 30 + 4,
                               fill: isFrom ? (failed ? '#ffebee' : '#fff8e1') : '#e8f5e9', rx: 6 }));
    }
    const trueQ = count === null ? null : countQuality(scale, count);
    const fill = trueQ ? qualityColour(scale, trueQ) : '#bdbdbd';
    const shown = count === null ? 0 : Math.min(count, top);
    if (count !== null && count > top) {
      const h = top * block;
      g.append(svgEl('rect', { x, y: tableY - h, width: 26, height: h - 1, fill,
                               stroke: '#37474f', 'stroke-width': 0.8, rx: 2,
                               class: 'block compressed' }));
      const yb = tableY - h / 2;
      g.append(svgEl('path', { d: `M ${x - 2} ${yb + 3} l 10 -6 l 10 6 l 10 -6`,
                               fill: 'none', stroke: '#fff', 'stroke-width': 3 }));
    } else {
      for (let k = 0; k < shown; k++) {
        g.append(svgEl('rect', { x, y: tableY - (k + 1) * block, width: 26, height: block - 1,
                                 fill, stroke: '#37474f', 'stroke-width': 0.8, rx: 2,
                                 class: 'block' }));
      }
    }
    // click target for editing the initial counts
    const hit = svgEl('rect', { x: x - 4, y: 30, width: 34, height: tableY - 30,
                                fill: 'transparent', class: 'edit-target' });
    hit.addEventListener('click', (ev) => editColumn(i, ev, hit));
    g.append(hit);
    const full = count === null ? '?' : (labels ? labels[i] : String(count));
    const label = svgEl('text', { x: x + 13, y: tableY - shown * block - 5, 'text-anchor': 'middle',
                                  class: 'count-label' + (count !== null && count > top ? ' tall' : '') },
                        full.length > 9 ? Number(full).toExponential(2) : full);
    g.append(label);
    g.append(svgEl('title', {}, count === null ? `"${full}" is not a count` : `column ${i + 1}: ${full} blocks`));
    // belief bars
    const bx0 = x + 34;
    const barH = tableY - 40;
    names.forEach((n, j) => {
      const d = degrees[i][n] || 0;
      const bx = bx0 + j * (barW + 2);
      g.append(svgEl('rect', { x: bx, y: 40, width: barW, height: barH, fill: '#f1f3f4' }));
      if (d > 0) {
        const bar = svgEl('rect', { x: bx, y: tableY - d * barH, width: barW, height: d * barH,
                                    fill: QUALITY_COLOURS[j % QUALITY_COLOURS.length] });
        bar.append(svgEl('title', {}, `${n}(${i + 1}) = ${fmt(d)}`));
        g.append(bar);
      }
    });
    g.append(svgEl('line', { x1: bx0 - 1, y1: 40 + barH / 2, x2: bx0 + names.length * (barW + 2) - 1,
                             y2: 40 + barH / 2, stroke: '#90a4ae', 'stroke-dasharray': '3 2' }));
    const cx = x + (colW - 14) / 2;
    g.append(svgEl('text', { x: cx, y: tableY + 20, 'text-anchor': 'middle', class: 'col-number' },
                   `column ${i + 1}`));
    g.append(svgEl('text', { x: cx, y: tableY + 36, 'text-anchor': 'middle', class: 'believed',
                             fill: q === names[0] || q === null ? '#616161' : qualityColour(scale, q) },
                   q === null ? (count === null ? 'not a count' : 'above the scale') : `believes ${cap(q)}`));
    if (goal) {
      let mark = '';
      let cls = 'goal-label';
      if (achieved) { mark = achieved[i] ? ' \u2713' : ' \u2717'; cls += achieved[i] ? ' ok' : ' bad'; }
      g.append(svgEl('text', { x: cx, y: tableY + 52, 'text-anchor': 'middle', class: cls },
                     `goal ${cap(goal[i])}${mark}`));
    }
    svg.append(g);
  });
  if (action) {
    const fx = left + (action[0] - 1) * colW + 13;
    const tx = left + (action[1] - 1) * colW + 13;
    const y = 22;
    const path = svgEl('path', { d: `M ${fx} ${y + 8} C ${fx} ${y - 10}, ${tx} ${y - 10}, ${tx} ${y + 8}`,
                                 fill: 'none', stroke: failed ? '#c62828' : '#37474f',
                                 'stroke-width': 2, 'marker-end': 'url(#arrow)' });
    const defs = svgEl('defs');
    const marker = svgEl('marker', { id: 'arrow', viewBox: '0 0 10 10', refX: 8, refY: 5,
                                     markerWidth: 6, markerHeight: 6, orient: 'auto-start-reverse' });
    marker.append(svgEl('path', { d: 'M 0 0 L 10 5 L 0 10 z', fill: failed ? '#c62828' : '#37474f' }));
    defs.append(marker);
    svg.prepend(defs);
    svg.append(path);
  }
  // legend
  const legend = el('div', { class: 'legend' });
  names.forEach((n, j) => legend.append(el('span', { class: 'swatch-item' },
    el('span', { class: 'swatch', style: `background:${QUALITY_COLOURS[j % QUALITY_COLOURS.length]}` }), n)));
  legend.append(el('span', { class: 'legend-note' },
    'stacks: true counts (coloured by their true quality) \u00b7 bars: the robot\'s degrees of belief (dashed: 0.5)'));
  $('world').replaceChildren(svg, legend);
}

function editColumn(i, ev, hit) {
  const counts = drawableCounts().map((c) => (c === null ? 0 : Math.min(c, topCount(currentScale()) + 1)));
  const box = hit.getBoundingClientRect();
  const up = ev.clientY < box.top + box.height / 2;
  const top = topCount(currentScale());
  counts[i] = Math.max(0, Math.min(top, counts[i] + (up ? 1 : -1)));
  $('initial').value = counts.join(',');
  clearResult();
}

function clearResult() {
  if (pending.solve) pending.solve.abort();
  state.result = null;
  state.step = 0;
  $('status').textContent = '';
  showError(scenarioProblem(currentScale()));
  drawAll();
}

// ---------------------------------------------------------------- stepping

function setStep(k) {
  const r = state.result;
  const max = r && r.trace ? r.trace.length - 1 : 0;
  state.step = Math.max(0, Math.min(max, k));
  $('slider').value = state.step;
  drawStep();
}

function drawStep() {
  drawWorld();
  drawBeliefTable();
  drawStepLabel();
  drawPlan();
}

function drawStepLabel() {
  const r = state.result;
  if (!r || !r.trace) {
    $('step-label').textContent = 'Press Solve to plan.';
    return;
  }
  const s = r.trace[state.step];
  const n = r.trace.length - 1;
  let text = `Step ${state.step} of ${n}`;
  if (s.action) text += `: move(${s.action[0]},${s.action[1]})`;
  else text += ': the observed situation S0';
  if (s.failed) text += ' \u2014 FAILED: the column was truly empty';
  $('step-label').textContent = text;
}

function drawPlan() {
  const r = state.result;
  const box = $('plan');
  if (!r) { box.replaceChildren(); return; }
  const items = r.plan.map(([f, t], i) => {
    const step = i + 1;
    const b = el('button', { type: 'button', class: 'move' + (step === state.step ? ' current' : '') +
                             (r.trace && r.trace[step].failed ? ' failed' : '') },
                 `${f}\u2192${t}`);
    b.addEventListener('click', () => setStep(step));
    return b;
  });
  let headText;
  if (r.moves > 0) headText = `Plan (${r.moves} move${r.moves === 1 ? '' : 's'}, ${r.planner}):`;
  else if (r.reached) headText = 'Plan: no moves needed.';
  else headText = 'Plan: no moves; no plan reaches the goal in belief, and moving brings it no closer.';
  const head = el('span', { class: 'label', id: 'plan-head' }, headText);
  box.replaceChildren(head, ...items);
}

// ---------------------------------------------------------------- tables

function drawBeliefTable() {
  const scale = currentScale();
  const names = qualityNames(scale).slice().reverse();
  const r = state.result;
  const box = $('belief-table');
  if (!r || !r.trace) {
    box.replaceChildren(el('p', { class: 'hint' }, 'Solve a scenario to see the belief fluents step by step.'));
    return;
  }
  const s = r.trace[state.step];
  const n = s.counts.length;
  const table = el('table', { class: 'data', id: 'beliefs-now' });
  const head = el('tr', {}, el('th', {}, 'Columns'));
  for (let i = 1; i <= n; i++) head.append(el('th', {}, i));
  table.append(el('thead', {}, head));
  const body = el('tbody');
  for (const q of names) {
    const row = el('tr', {}, el('th', {}, `${q}(n,s)`));
    for (let i = 0; i < n; i++) {
      const d = s.degrees[i][q];
      const td = el('td', { class: 'degree' }, fmt(d));
      if (d > 0) td.style.background = shade(qualityColour(scale, q), d);
      if (r.goal[i] === q && (r.model === 'paper' ? d > 0.5 : d >= 1)) td.classList.add('goal-held');
      row.append(td);
    }
    body.append(row);
  }
  const brow = el('tr', { class: 'sep' }, el('th', {}, 'believe(n,s)'));
  s.believed.forEach((q) => brow.append(el('td', {}, cap(q))));
  body.append(brow);
  const grow = el('tr', {}, el('th', {}, 'goal(n)'));
  r.goal.forEach((q) => grow.append(el('td', {}, cap(q))));
  body.append(grow);
  const crow = el('tr', {}, el('th', {}, 'true blocks'));
  s.counts.forEach((c) => crow.append(el('td', {}, c)));
  body.append(crow);
  table.append(body);
  box.replaceChildren(table, el('p', { class: 'hint', id: 'goal-test-hint' },
    r.model === 'paper' ? 'Outlined: the goal quality has degree above 0.5 (the goal test).'
      : `Degrees of the ${r.model} model: the chance that the column is in the quality. Outlined: the column is certainly in its goal quality.`));
}

function shade(hex, d) {
  const a = Math.round((0.15 + 0.55 * d) * 255).toString(16).padStart(2, '0');
  return hex + a;
}

// The paper's Tables 3-5: five rows, achieved/failed columns marked.
function drawResult() {
  const r = state.result;
  const box = $('result');
  if (!r) {
    box.replaceChildren(el('p', { class: 'hint' }, 'No result yet.'));
    return;
  }
  const n = r.initial.length;
  const table = el('table', { class: 'data result', id: 'result-table' });
  const head = el('tr', {}, el('th', {}, 'Columns'));
  for (let i = 1; i <= n; i++) {
    head.append(el('th', { class: r.achieved[i - 1] ? 'achieved' : 'failed' }, i));
  }
  table.append(el('thead', {}, head));
  const rows = [
    ['initial', 'Initially blocks in col.', r.initial],
    ['observed', 'Assigned qualities in initial sit.', r.observed.map(cap)],
    ['goal', 'Goal', r.goal.map(cap)],
    ['final', 'Finally blocks in col.', r.final],
    ['achieved', 'Goal achievement', r.achieved.map((a) => (a ? 'yes' : 'no'))],
  ];
  const body = el('tbody');
  for (const [key, label, cells] of rows) {
    const tr = el('tr', { 'data-row': key }, el('th', {}, label));
    cells.forEach((c, i) => tr.append(el('td', { 'data-row': key, 'data-col': i + 1,
      class: r.achieved[i] ? 'achieved' : 'failed' }, c)));
    body.append(tr);
  }
  table.append(body);
  const ok = r.achieved.filter((a) => a).length;
  const moves = ` after ${r.moves} move${r.moves === 1 ? '' : 's'}` +
    `${r.failed ? `, ${r.failed} of them failed in the world` : ''}`;
  let belief;
  if (r.model === 'paper') {
    if (r.reached) belief = `The robot believes the goal is reached${moves}.`;
    else if (r.planner === 'robust') {
      belief = `The paper model does not believe the goal reached${moves} (the robust planner maximises the probability of success instead).`;
    } else belief = `No plan reaches the goal in belief; this is the closest situation${moves}.`;
  } else {
    belief = r.reached
      ? `Under the ${r.model} model the goal is certainly reached${moves}: probability of success 1.`
      : `Under the ${r.model} model the goal is not certain${moves}: probability of success ${probabilityText(r)}.`;
  }
  if (r.model === 'paper' && r.p_success !== undefined) {
    belief += ` Probability of success (uniform prior): ${probabilityText(r)}.`;
  }
  const summary = el('p', { class: 'summary', id: 'result-summary' },
    `${belief} In the world, ${ok} of ${n} columns reached their goal.`);
  const why = el('ul', { class: 'why', id: 'result-why' });
  r.achieved.forEach((a, i) => { if (!a) why.append(el('li', { 'data-col': i + 1 }, failureText(r, i))); });
  box.replaceChildren(table, summary, ...(why.children.length ? [why] : []), downloadBar());
}

function probabilityText(r) {
  const dec = String(Math.round(r.p_success * 10000) / 10000);
  const exact = r.p_success_exact;
  return exact && exact.includes('/') ? `${dec} (exactly ${exact})` : dec;
}

// Why column i failed in the world, from the counts and what the robot
// assumed: "3 blocks added, but it held 5, not 8: it ends with 8 blocks,
// still medium, not large".
function failureText(r, i) {
  const scale = currentScale();
  const put = r.plan.filter(([, t]) => t === i + 1).length;
  const failedTakes = r.trace ? r.trace.filter((s) => s.failed && s.action && s.action[0] === i + 1).length : 0;
  const take = r.plan.filter(([f]) => f === i + 1).length - failedTakes;
  const net = put - take;
  let moved;
  if (net > 0) moved = `${net} block${net === 1 ? '' : 's'} added`;
  else if (net < 0) moved = `${-net} block${net === -1 ? '' : 's'} taken`;
  else moved = put + take > 0 ? 'as many blocks added as taken' : 'no blocks moved';
  const idx = qualityNames(scale).indexOf(r.observed[i]);
  const proto = scale.granularity ? scale.granularity * idx : null;
  let held = `it held ${r.initial[i]}`;
  if (r.model === 'paper' && proto !== null && proto !== r.initial[i]) {
    held += `, not ${proto} (the prototype of ${r.observed[i]} it assumed)`;
  }
  const finalQ = countQuality(scale, r.final[i]);
  const still = finalQ === r.observed[i] ? `still ${finalQ}` : `${finalQ}`;
  const q = scale.qualities.find((x) => x.name === r.goal[i]);
  const range = q.min === q.max ? `${q.min}` : `${q.min}\u2013${q.max}`;
  const fails = failedTakes ? `; ${failedTakes} move${failedTakes === 1 ? '' : 's'} from it failed, as it was truly empty` : '';
  return `Column ${i + 1}: ${moved}, but ${held}: it ends with ${r.final[i]} block${r.final[i] === 1 ? '' : 's'}, ` +
    `${still}, not ${r.goal[i]} (${range})${fails}.`;
}

// Downloads: the plan and trace as JSON, each figure as SVG, and a link
// that reproduces the scenario.
function download(name, type, text) {
  const url = URL.createObjectURL(new Blob([text], { type }));
  const a = el('a', { href: url, download: name });
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 1000);
}

function svgText(node) {
  const clone = node.cloneNode(true);
  clone.setAttribute('xmlns', SVG_NS);
  return '<?xml version="1.0" encoding="UTF-8"?>\n' + new XMLSerializer().serializeToString(clone);
}

function downloadBar() {
  const r = state.result;
  const bar = el('div', { class: 'downloads', id: 'downloads' }, el('span', { class: 'label' }, 'Download:'));
  const button = (id, text, fn) => {
    const b = el('button', { type: 'button', id, class: 'download' }, text);
    b.addEventListener('click', fn);
    bar.append(b);
  };
  button('download-json', 'plan and trace (JSON)', () =>
    download('qgolog-result.json', 'application/json', JSON.stringify(r, null, 2)));
  button('download-world', 'world picture (SVG)', () => {
    const svg = $('world').querySelector('svg');
    if (svg) download('qgolog-world.svg', 'image/svg+xml', svgText(svg));
  });
  button('download-tree', 'tree (SVG)', () => {
    if (state.treeSvg) download('qgolog-tree.svg', 'image/svg+xml', state.treeSvg);
  });
  bar.append(el('a', { id: 'download-membership', class: 'download',
    href: `/api/figure/membership.svg?scale=${encodeURIComponent(currentScale().name)}`,
    download: `membership-${currentScale().name}.svg` }, 'membership functions (SVG)'));
  bar.append(el('a', { id: 'scenario-link', class: 'download', href: scenarioUrl() }, 'link to this scenario'));
  return bar;
}

function scenarioParams() {
  return new URLSearchParams({ initial: $('initial').value, goal: $('goal').value,
                               scale: $('scale').value, planner: $('planner').value,
                               model: $('model').value });
}

function scenarioUrl() {
  return `${location.origin}${location.pathname}?${scenarioParams()}`;
}

async function drawTable1() {
  const scale = currentScale();
  const input = $('table1-count');
  const top = topCount(scale);
  input.max = top;
  const count = input.value.trim();
  const box = $('table1');
  const c = freshSignal('table1');
  if (!/^\d+$/.test(count) || count.length > 15 || Number(count) > top) {
    box.replaceChildren(el('p', { class: 'error' },
      `Give a count from 0 to ${top}, the top of the ${scale.name} scale.`));
    return;
  }
  try {
    const t = await api(`/api/beliefs?count=${encodeURIComponent(count)}&scale=${encodeURIComponent(scale.name)}`,
                        { signal: c.signal });
    if (!isLatest('table1', c)) return;
    const names = t.qualities.slice().reverse();
    const table = el('table', { class: 'data table1' });
    const qrow = el('tr', {}, el('th', {}, 'Qualities'));
    let k = 0;
    while (k < t.rows.length) {
      const q = t.rows[k].quality;
      let span = 0;
      while (k + span < t.rows.length && t.rows[k + span].quality === q) span++;
      qrow.append(el('th', { colSpan: span, class: 'qgroup' }, cap(q)));
      k += span;
    }
    const crow = el('tr', {}, el('th', {}, 'Blocks in col.'));
    t.rows.forEach((row) => crow.append(el('th', { class: row.count === t.count ? 'seen' : '' }, row.count)));
    table.append(el('thead', {}, qrow, crow));
    const body = el('tbody');
    for (const q of names) {
      const tr = el('tr', {}, el('th', {}, `${q}(n,s)`));
      t.rows.forEach((row) => {
        const d = row.degrees ? row.degrees[q] : 0;
        const td = el('td', { class: 'degree' }, fmt(d));
        if (d > 0) td.style.background = shade(qualityColour(scale, q), d);
        tr.append(td);
      });
      body.append(tr);
    }
    table.append(body);
    box.replaceChildren(table);
  } catch (e) {
    if (aborted(e) || !isLatest('table1', c)) return;
    box.replaceChildren(el('p', { class: 'error' }, e.message));
  }
}

function drawMembership() {
  const scale = currentScale();
  const img = el('img', { src: `/api/figure/membership.svg?scale=${encodeURIComponent(scale.name)}`,
                          alt: `membership functions of the ${scale.name} scale`, class: 'figure' });
  $('membership').replaceChildren(img);
}

// ---------------------------------------------------------------- the tree

async function drawTree() {
  const box = $('tree');
  const scale = currentScale();
  const r = state.result;
  const c = freshSignal('tree');
  if (!r && scenarioProblem(scale)) {
    state.treeSvg = null;
    box.replaceChildren(el('p', { class: 'hint' }, 'Correct the scenario above to see its tree.'));
    return;
  }
  const initial = r ? r.initial.join(',') : $('initial').value;
  const goal = r ? r.goal.join(',') : $('goal').value;
  const params = new URLSearchParams({ initial, goal, scale: scale.name,
                                       depth: $('tree-depth').value, format: 'svg' });
  if (r) {
    params.set('plan', r.plan.map(([f, t]) => `${f}-${t}`).join(','));
  } else {
    params.set('plan', '');
  }
  if (state.focus !== null) params.set('focus', state.focus);
  try {
    const svg = await api(`/api/tree?${params}`, { signal: c.signal });
    if (!isLatest('tree', c)) return;
    state.treeSvg = svg;
    box.innerHTML = svg.replace(/^<\?xml[^>]*>\s*/, '');
    box.querySelectorAll('g.situation').forEach((g) => {
      g.addEventListener('click', () => {
        state.focus = g.getAttribute('data-path');
        drawTree();
      });
    });
  } catch (e) {
    if (aborted(e) || !isLatest('tree', c)) return;
    state.treeSvg = null;
    box.replaceChildren(el('p', { class: 'error' }, e.message));
  }
}

// ---------------------------------------------------------------- solving

async function solve(ev) {
  if (ev) ev.preventDefault();
  const c = freshSignal('solve');
  if (pending.tree) pending.tree.abort();
  const problem = scenarioProblem(currentScale());
  if (problem) {
    state.result = null;
    showError(problem);
    $('status').textContent = '';
    drawAll();
    return;
  }
  showError(null);
  const body = {
    initial: parseCounts($('initial').value),
    goal: parseGoal($('goal').value),
    scale: currentScale().name,
    planner: $('planner').value,
    model: $('model').value,
    trace: true,
  };
  $('status').textContent = 'Solving\u2026';
  try {
    const t0 = performance.now();
    const r = await api('/api/solve', { method: 'POST', headers: { 'Content-Type': 'application/json' },
                                        body: JSON.stringify(body), signal: c.signal });
    if (!isLatest('solve', c)) return;
    state.result = r;
    state.focus = null;
    const slider = $('slider');
    slider.max = r.trace.length - 1;
    setStep(0);
    drawResult();
    drawTree();
    $('status').textContent = `Solved in ${Math.round(performance.now() - t0)} ms.`;
    history.replaceState(null, '', `?${scenarioParams()}`);
    document.body.dataset.solved = 'true';
  } catch (e) {
    if (aborted(e) || !isLatest('solve', c)) return;
    state.result = null;
    showError(e.message);
    $('status').textContent = '';
    drawAll();
  }
}

function drawAll() {
  $('slider').max = state.result && state.result.trace ? state.result.trace.length - 1 : 0;
  drawStep();
  drawResult();
  drawTree();
}

function loadPreset(name) {
  const p = PRESETS[name];
  $('initial').value = p.initial.join(',');
  $('goal').value = p.goal;
  $('scale').value = 'paper';
  return solve();
}

async function init() {
  try {
    const s = await api('/api/scales');
    state.scales = s.scales;
  } catch (e) {
    showError(`Cannot load the scales: ${e.message}`);
    return;
  }
  const select = $('scale');
  for (const sc of state.scales) {
    const ranges = sc.qualities.map((q) => `${q.name} ${q.min === q.max ? q.min : q.min + '\u2013' + q.max}`).join(', ');
    select.append(el('option', { value: sc.name, title: ranges }, sc.name));
  }
  select.value = 'paper';
  // A URL made by "link to this scenario" fills the form and solves it.
  const q = new URLSearchParams(location.search);
  const fromUrl = q.has('initial');
  if (fromUrl) {
    $('initial').value = q.get('initial');
    if (q.has('goal')) $('goal').value = q.get('goal');
    for (const key of ['scale', 'planner', 'model']) {
      const v = q.get(key);
      if (v !== null && [...$(key).options].some((o) => o.value === v)) $(key).value = v;
    }
  }
  $('solve-form').addEventListener('submit', solve);
  document.querySelectorAll('button.preset').forEach((b) =>
    b.addEventListener('click', () => loadPreset(b.dataset.table)));
  $('first').addEventListener('click', () => setStep(0));
  $('prev').addEventListener('click', () => setStep(state.step - 1));
  $('next').addEventListener('click', () => setStep(state.step + 1));
  $('last').addEventListener('click', () => setStep(Infinity));
  $('slider').addEventListener('input', (e) => setStep(Number(e.target.value)));
  $('initial').addEventListener('change', clearResult);
  $('goal').addEventListener('change', clearResult);
  $('scale').addEventListener('change', () => {
    const top = topCount(currentScale());
    const t1 = $('table1-count');
    if (/^\d+$/.test(t1.value) && Number(t1.value) > top) t1.value = top;
    clearResult(); drawMembership(); drawTable1();
  });
  $('tree-depth').addEventListener('change', drawTree);
  $('table1-count').addEventListener('change', drawTable1);
  document.addEventListener('keydown', (e) => {
    if (e.target.tagName === 'INPUT' && e.target.type !== 'range') return;
    if (e.key === 'ArrowRight') setStep(state.step + 1);
    if (e.key === 'ArrowLeft') setStep(state.step - 1);
  });
  drawAll();
  drawMembership();
  drawTable1();
  document.body.dataset.ready = 'true';
  if (fromUrl) solve();
}

init();

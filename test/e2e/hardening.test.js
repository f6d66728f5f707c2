// Browser tests of issue 13's web explorer items, in headless Chromium.
//   node test/e2e/hardening.test.js http://127.0.0.1:PORT/
// Each check prints "ok - ..."; the first failure ends the run with exit
// status 1.  Slow answers are made with page.route (a request held back
// until a newer one is answered), so nothing depends on the machine's speed.
'use strict';

const fs = require('fs');
const path = require('path');
const { chromium } = require('playwright-core');

const url = process.argv[2];
if (!url) {
  console.error('usage: node hardening.test.js URL');
  process.exit(2);
}

function check(cond, what) {
  if (!cond) throw new Error(`check failed: ${what}`);
  console.log(`ok - ${what}`);
}

async function fresh(browser, problems) {
  const page = await browser.newPage({ viewport: { width: 1400, height: 1000 }, acceptDownloads: true });
  page.on('pageerror', (e) => problems.push(`page error: ${e.message}`));
  page.setDefaultTimeout(20000);
  return page;
}

async function ready(page, where) {
  await page.goto(where || url);
  await page.waitForSelector('body[data-ready="true"]');
}

async function solved(page) {
  await page.waitForFunction(() => document.body.dataset.solved === 'true');
}

async function setInitial(page, text) {
  await page.fill('#initial', text);
  await page.dispatchEvent('#initial', 'change');
}

async function serverError(page, body) {
  return page.evaluate(async (b) => {
    const r = await fetch('/api/solve', { method: 'POST', headers: { 'Content-Type': 'application/json' },
                                          body: JSON.stringify(b) });
    return (await r.json()).error;
  }, body);
}

// WCAG contrast ratio of two CSS colours "rgb(r, g, b)".
function contrast(a, b) {
  const lum = (c) => {
    const [r, g, bl] = c.match(/\d+(\.\d+)?/g).slice(0, 3).map(Number).map((v) => {
      const s = v / 255;
      return s <= 0.03928 ? s / 12.92 : ((s + 0.055) / 1.055) ** 2.4;
    });
    return 0.2126 * r + 0.7152 * g + 0.0722 * bl;
  };
  const [l1, l2] = [lum(a), lum(b)].sort((x, y) => y - x);
  return (l1 + 0.05) / (l2 + 0.05);
}

async function staleSolve(browser, problems) {
  const page = await fresh(browser, problems);
  await ready(page);
  // The first solve is held back until Table 5 is solved, then answered
  // with the server's time-out error: it must change nothing.
  let release;
  const held = new Promise((r) => { release = r; });
  let first = true;
  await page.route('**/api/solve', async (route) => {
    if (first) {
      first = false;
      await held;
      await route.fulfill({ status: 503, contentType: 'application/json',
        body: JSON.stringify({ error: 'The request took longer than the time limit of 10 s; try a smaller problem or another planner.' }) })
        .catch(() => {});
    } else {
      await route.continue();
    }
  });
  await page.fill('#initial', '12,12,12,12,12,12,0,0,0,0,0,0');
  await page.fill('#goal', 'M,M,M,M,M,M,M,M,M,M,M,M');
  await page.click('#solve');
  await page.click('#load-table5');
  await solved(page);
  release();
  await page.waitForTimeout(500);
  const finals = await page.$$eval('#result-table td[data-row="final"]', (tds) => tds.map((t) => t.textContent));
  check(finals.join(' ') === '8 0 3 4 10', 'a late answer of an older solve does not replace Table 5');
  check(await page.isHidden('#error'), 'and shows no time-out error');
  await page.unroute('**/api/solve');

  // The same for the tree: an older tree request answered late.
  let releaseTree;
  const heldTree = new Promise((r) => { releaseTree = r; });
  let firstTree = true;
  await page.route('**/api/tree*', async (route) => {
    if (firstTree) {
      firstTree = false;
      await heldTree;
      await route.fulfill({ status: 400, contentType: 'application/json',
                            body: JSON.stringify({ error: 'late tree answer' }) }).catch(() => {});
    } else {
      await route.continue();
    }
  });
  await page.selectOption('#tree-depth', '1');
  await page.selectOption('#tree-depth', '2');
  await page.waitForFunction(() => document.querySelectorAll('#tree g.situation').length > 1);
  releaseTree();
  await page.waitForTimeout(500);
  check(!(await page.textContent('#tree')).includes('late tree answer'), 'a late tree answer does not replace the newer tree');
  check(await page.$$eval('#tree g.situation', (gs) => gs.length) > 1, 'the newer tree stays');
  await page.close();
}

async function largeCounts(browser, problems) {
  const page = await fresh(browser, problems);
  await ready(page);
  const before = problems.length;
  await setInitial(page, '13,2');
  check(problems.length === before, '"13,2" raises no JavaScript error');
  const shown = await page.textContent('#error');
  const server = await serverError(page, { initial: [13, 2], goal: ['L', 'Z', 'S', 'S', 'L'], trace: true });
  check(!(await page.isHidden('#error')) && shown === server,
        `"13,2" gets the server's message, once: "${shown}"`);
  const labels = await page.$$eval('#world .count-label', (ts) => ts.map((t) => t.textContent));
  check(labels.join(' ') === '13 2', 'the picture shows the counts typed, not a stale one');
  await page.click('#solve');
  await page.waitForTimeout(200);
  check((await page.textContent('#error')) === server, 'Solve gives the same single message');
  check((await page.textContent('#tree')).includes('Correct the scenario'), 'the tree panel shows no second, differently worded error');

  await setInitial(page, '99999999999999999999,2,0,1,1');
  const blocks = await page.$$eval('#world g.column[data-column="1"] rect.block', (rs) => rs.length);
  check(blocks === 1, 'a huge count is drawn as one compressed stack, not one block per count');
  const label = await page.textContent('#world g.column[data-column="1"] .count-label');
  check(label === '1.00e+20', `its count is written (${label})`);
  const msg = await page.textContent('#error');
  check(msg === 'initial: count 99999999999999999999 is above the top of the scale (12).', `and refused as the server does: "${msg}"`);
  await setInitial(page, '30,2');
  const tall = await page.$$eval('#world g.column[data-column="1"] rect.compressed', (rs) => rs.length);
  check(tall === 1, 'a column taller than the picture is drawn compressed');
  await page.close();
}

async function planTexts(browser, problems) {
  const page = await fresh(browser, problems);
  await ready(page);
  // Every column seen as zero: no move is possible, the goal is unreachable.
  await page.fill('#initial', '0,0');
  await page.fill('#goal', 'S,S');
  await page.click('#solve');
  await solved(page);
  const head = await page.textContent('#plan-head');
  check(!head.includes('no moves needed'), `an unreachable goal is not "no moves needed" (${head})`);
  check((await page.textContent('#result-summary')).includes('No plan reaches the goal in belief'), 'the summary says the goal is not reached');

  // The tree before any plan is marked: title and legend fit in the figure.
  await page.fill('#initial', '5,3,0,7,10');
  await page.dispatchEvent('#initial', 'change');
  await page.fill('#goal', 'L,Z,S,S,L');
  await page.dispatchEvent('#goal', 'change');
  await page.selectOption('#tree-depth', '1');
  await page.waitForFunction(() => document.querySelectorAll('#tree g.situation').length > 1);
  const fits = await page.$eval('#tree svg', (svg) => {
    const w = Number(svg.getAttribute('width'));
    return [...svg.querySelectorAll('text')].every((t) => {
      const b = t.getBBox();
      return b.x >= 0 && b.x + b.width <= w + 0.5;
    });
  });
  check(fits, 'every text of the tree (title, legend, note) lies inside the figure');
  const svgText = await page.textContent('#tree svg');
  check(svgText.includes('+k: k more possible moves'), 'the tree legend explains "+16"');
  await page.close();
}

async function failedChip(browser, problems) {
  const page = await fresh(browser, problems);
  await ready(page);
  // Column 1 holds 1 block but is seen as small: taking 3 fails twice.
  await page.fill('#initial', '1,0');
  await page.fill('#goal', 'Z,S');
  await page.click('#solve');
  await solved(page);
  const failedStep = await page.evaluate(() => {
    const chips = [...document.querySelectorAll('#plan .move')];
    return chips.findIndex((c) => c.classList.contains('failed')) + 1;
  });
  check(failedStep > 0, `a move fails in the world (step ${failedStep})`);
  await page.evaluate((k) => { document.querySelectorAll('#plan .move')[k - 1].click(); }, failedStep);
  const [fg, bg] = await page.$eval('#plan .move.current.failed', (b) => {
    const s = getComputedStyle(b);
    return [s.color, s.backgroundColor];
  });
  const ratio = contrast(fg, bg);
  check(ratio >= 4.5, `the current failed move is readable (contrast ${ratio.toFixed(1)} : 1, ${fg} on ${bg})`);
  const label = await page.textContent('#step-label');
  check(label.includes('FAILED: the column was truly empty'), `the step says why the move failed: "${label}"`);
  await page.close();
}

async function fineScale(browser, problems) {
  const page = await fresh(browser, problems);
  await ready(page);
  await page.waitForSelector('#table1 table');
  await page.selectOption('#scale', 'fine');
  await page.waitForFunction(() => document.querySelector('#table1 table .seen'));
  check(await page.$('#table1 .error') === null, 'the fine scale shows Table 1, not a red error');
  check(await page.inputValue('#table1-count') === '10', 'its count is kept within the scale (10)');
  await page.close();
}

async function resultAndDownloads(browser, problems) {
  const page = await fresh(browser, problems);
  await ready(page);
  await page.click('#load-table5');
  await solved(page);
  const why = await page.textContent('#result-why li[data-col="1"]');
  check(why.includes('3 blocks added, but it held 5, not 8') && why.includes('still medium, not large'),
        `why column 1 failed: "${why}"`);

  const dir = fs.mkdtempSync(path.join(require('os').tmpdir(), 'qgolog-dl-'));
  const save = async (selector) => {
    const [dl] = await Promise.all([page.waitForEvent('download'), page.click(selector)]);
    const file = path.join(dir, dl.suggestedFilename());
    await dl.saveAs(file);
    return fs.readFileSync(file, 'utf8');
  };
  const json = JSON.parse(await save('#download-json'));
  check(json.plan.length === 6 && json.trace.length === 7 && json.final.join(' ') === '8 0 3 4 10',
        'the plan and trace download is the solve result (6 moves, 7 steps)');
  await page.waitForFunction(() => document.querySelectorAll('#tree g.situation').length > 1);
  const tree = await save('#download-tree');
  check(tree.startsWith('<?xml') && tree.includes('<svg') && tree.includes('Tree of situations'), 'the tree downloads as SVG');
  const world = await save('#download-world');
  check(world.startsWith('<?xml') && world.includes('xmlns="http://www.w3.org/2000/svg"') && world.includes('column 5'),
        'the world picture downloads as SVG');
  const membership = await save('#download-membership');
  check(membership.includes('<svg') && membership.includes('Membership functions'), 'the membership functions download as SVG');
  fs.rmSync(dir, { recursive: true, force: true });

  // The URL reproduces the scenario.
  await page.selectOption('#planner', 'robust');
  await page.selectOption('#model', 'probability');
  await page.click('#solve');
  await page.waitForFunction(() => /robust/.test(location.search) &&
    document.querySelector('#result-summary') &&
    document.querySelector('#result-summary').textContent.includes('probability'));
  const summary = await page.textContent('#result-summary');
  check(summary.includes('Under the probability model the goal is not certain') &&
        summary.includes('probability of success 0.25 (exactly 1/4)'),
        `p_success is shown and "reached" is the model's: "${summary}"`);
  await page.click('#last');
  const hint = await page.textContent('#goal-test-hint');
  check(hint.includes('probability model'), `the belief table says which model's degrees it shows: "${hint}"`);
  const held = await page.$$eval('#beliefs-now td.goal-held', (tds) => tds.length);
  check(held === 4, `only the 4 columns certainly in their goal are outlined (${held})`);
  const link = await page.getAttribute('#scenario-link', 'href');
  const page2 = await fresh(browser, problems);
  await ready(page2, link);
  await solved(page2);
  check(await page2.inputValue('#initial') === '5,3,0,7,10' && await page2.inputValue('#planner') === 'robust' &&
        await page2.inputValue('#model') === 'probability',
        'the scenario link fills the form');
  const finals = await page2.$$eval('#result-table td[data-row="final"]', (tds) => tds.map((t) => t.textContent));
  const finals1 = await page.$$eval('#result-table td[data-row="final"]', (tds) => tds.map((t) => t.textContent));
  check(finals.join(' ') === finals1.join(' '), `and solves the same scenario (${finals.join(' ')})`);
  await page2.close();
  await page.close();
}

(async () => {
  const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: ['--no-sandbox'] });
  const problems = [];
  try {
    await staleSolve(browser, problems);
    await largeCounts(browser, problems);
    await planTexts(browser, problems);
    await failedChip(browser, problems);
    await fineScale(browser, problems);
    await resultAndDownloads(browser, problems);
    check(problems.length === 0, `no errors in the pages${problems.length ? ': ' + problems.join('; ') : ''}`);
  } finally {
    await browser.close();
  }
})().catch((e) => {
  console.error(e.message);
  process.exit(1);
});

// End-to-end test of the QGolog explorer in headless Chromium.
//   node test/e2e/explorer.test.js http://127.0.0.1:PORT/
// Loads the page, runs the paper's Table 5, steps to the end of the plan,
// checks the final counts 8 0 3 4 10 and "no" for column 1, and saves a
// screenshot in test/e2e/screenshots/.  Exit status 0 when all is well.
'use strict';

const path = require('path');
const fs = require('fs');
const { chromium } = require('playwright-core');

const url = process.argv[2];
if (!url) {
  console.error('usage: node explorer.test.js URL');
  process.exit(2);
}

function check(cond, what) {
  if (!cond) throw new Error(`check failed: ${what}`);
  console.log(`ok - ${what}`);
}

(async () => {
  const shots = path.join(__dirname, 'screenshots');
  fs.mkdirSync(shots, { recursive: true });
  const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: ['--no-sandbox'] });
  const problems = [];
  try {
    const page = await browser.newPage({ viewport: { width: 1400, height: 1000 } });
    page.on('pageerror', (e) => problems.push(`page error: ${e.message}`));
    page.on('console', (m) => { if (m.type() === 'error') problems.push(`console: ${m.text()}`); });
    page.setDefaultTimeout(20000);

    await page.goto(url);
    await page.waitForSelector('body[data-ready="true"]');
    check(await page.title() !== '', 'the page loads');

    await page.click('#load-table5');
    await page.waitForSelector('body[data-solved="true"]');
    check(await page.inputValue('#initial') === '5,3,0,7,10', 'Table 5 is loaded');

    await page.click('#last');
    const max = await page.getAttribute('#slider', 'max');
    const value = await page.inputValue('#slider');
    check(Number(max) > 0 && value === max, `stepped to the end of the plan (step ${value} of ${max})`);
    const label = await page.textContent('#step-label');
    check(label.includes(`Step ${max} of ${max}`), `the step label says "${label}"`);

    const finals = await page.$$eval('#result-table td[data-row="final"]', (tds) => tds.map((t) => t.textContent.trim()));
    check(finals.join(' ') === '8 0 3 4 10', `final counts are ${finals.join(' ')}`);
    const achieved = await page.$$eval('#result-table td[data-row="achieved"]', (tds) => tds.map((t) => t.textContent.trim()));
    check(achieved[0] === 'no', 'column 1 did not reach its goal ("no")');
    check(achieved.slice(1).every((a) => a === 'yes'), 'columns 2-5 reached theirs ("yes")');
    const failedClass = await page.getAttribute('#result-table td[data-row="achieved"][data-col="1"]', 'class');
    check(failedClass.includes('failed'), 'column 1 is marked as failed');

    // the world at the last step shows the final true counts
    const worldCounts = await page.$$eval('#world .count-label', (ts) => ts.map((t) => t.textContent));
    check(worldCounts.join(' ') === '8 0 3 4 10', 'the columns picture shows the final counts');

    // belief table, tree, membership functions, Table 1
    check(await page.$('#beliefs-now') !== null, 'the belief table is shown');
    await page.waitForSelector('#tree svg g.situation');
    const nodes = await page.$$eval('#tree g.situation', (gs) => gs.length);
    check(nodes > 1, `the situation tree has ${nodes} situations`);
    await page.waitForSelector('#table1 table');
    const img = await page.$eval('#membership img', (i) => i.complete && i.naturalWidth > 0);
    check(img, 'the membership functions are drawn');

    await page.screenshot({ path: path.join(shots, 'explorer.png'), fullPage: true });
    console.log(`screenshot: ${path.join(shots, 'explorer.png')}`);
    check(problems.length === 0, `no errors in the page${problems.length ? ': ' + problems.join('; ') : ''}`);
  } finally {
    await browser.close();
  }
})().catch((e) => {
  console.error(e.message);
  process.exit(1);
});

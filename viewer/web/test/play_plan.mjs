// node play_plan.mjs PAGE.html SCREENSHOT_DIR [--expect-tools N]
// Opens a viewer page in headless Chromium (Debian's /usr/bin/chromium, or
// STANCE_CHROMIUM) through playwright-core, steps through every node, takes
// screenshots, checks that the robot and the environment are drawn and that the
// page logs no error; then plays it with the button and the slider, and draws its
// filmstrip. Exits non-zero with the reason on the first failed check.
import { chromium } from 'playwright-core';
import { mkdirSync } from 'node:fs';
import { resolve } from 'node:path';
import { pathToFileURL } from 'node:url';

const [pagePath, shotDir, ...rest] = process.argv.slice(2);
if (!pagePath || !shotDir) {
  console.error('usage: node play_plan.mjs PAGE.html SCREENSHOT_DIR [--expect-tools N]');
  process.exit(2);
}
const expectTools = rest[0] === '--expect-tools' ? Number(rest[1]) : 0;
mkdirSync(shotDir, { recursive: true });

let failures = 0;
let checks = 0;
function check(condition, what) {
  ++checks;
  if (!condition) {
    ++failures;
    console.error(`FAILED: ${what}`);
  }
}

// Each pixel fraction must be at least this: the robot covers a few per cent of a
// 1000x700 view framed on the whole plan, the floor much more.
const minimum = { drawn: 0.2, robot: 0.01, environment: 0.1 };

const browser = await chromium.launch({
  executablePath: process.env.STANCE_CHROMIUM || '/usr/bin/chromium',
  args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
});
try {
  const page = await browser.newPage({ viewport: { width: 1000, height: 700 } });
  const errors = [];
  page.on('console', (message) => { if (message.type() === 'error') errors.push(message.text()); });
  page.on('pageerror', (error) => errors.push(String(error)));
  page.on('requestfailed', (request) => errors.push(`request failed: ${request.url()}`));
  page.on('request', (request) => {
    if (!request.url().startsWith('file:') && !request.url().startsWith('data:')) errors.push(`network: ${request.url()}`);
  });
  const url = pathToFileURL(resolve(pagePath)).href;
  await page.goto(url);
  await page.waitForFunction(() => window.stanceViewer && window.stanceViewer.ready, null, { timeout: 30000 });
  const count = await page.evaluate(() => window.stanceViewer.nodeCount);
  check(count > 0, 'the page has nodes');
  const shots = new Set([0, Math.floor(count / 2), count - 1]);
  for (let i = 0; i < count; ++i) {
    const summary = await page.evaluate((k) => window.stanceViewer.show(k), i);
    check(summary.node === i, `node ${i} is shown (got ${summary.node})`);
    check(summary.robotMeshes > 10, `node ${i}: robot meshes (${summary.robotMeshes})`);
    check(summary.contacts > 0, `node ${i}: contacts (${summary.contacts})`);
    check(summary.tools === expectTools, `node ${i}: ${summary.tools} held tools, expected ${expectTools}`);
    const coverage = await page.evaluate(() => window.stanceViewer.coverage());
    for (const [what, least] of Object.entries(minimum)) {
      check(coverage[what] >= least, `node ${i}: ${what} covers ${(100 * coverage[what]).toFixed(2)} % of the view, ` +
                                     `expected at least ${100 * least} %`);
    }
    if (shots.has(i)) {
      await page.screenshot({ path: `${shotDir}/node-${i}.png` });
      console.log(`node ${i}: drawn ${(100 * coverage.drawn).toFixed(1)} %, robot ${(100 * coverage.robot).toFixed(1)} %, ` +
                  `environment ${(100 * coverage.environment).toFixed(1)} %`);
    }
  }

  // The controls: Play advances, Pause stops, the slider jumps.
  await page.evaluate(() => window.stanceViewer.show(0));
  await page.click('#play');
  const target = Math.min(2, count - 1);
  await page.waitForFunction((k) => window.stanceViewer.summary().node >= k, target, { timeout: 10000 });
  await page.click('#play');
  const paused = await page.evaluate(() => window.stanceViewer.summary().node);
  await page.waitForTimeout(1200);
  check(await page.evaluate(() => window.stanceViewer.summary().node) === paused, 'pause stops the playback');
  const last = count - 1;
  await page.locator('#slider').fill(String(last));
  check(await page.evaluate(() => window.stanceViewer.summary().node) === last, 'the slider shows its node');
  check((await page.textContent('#node-label')).includes(`node ${last}`), 'the label names the node');
  await page.screenshot({ path: `${shotDir}/controls.png` });

  // The motion's time slider, when the plan has a motion: frames move the robot, and
  // Play runs through them.
  const frames = await page.evaluate(() => window.stanceViewer.frameCount);
  if (frames > 0) {
    check(await page.isVisible('#time'), 'the time slider is shown for a plan with a motion');
    const first = await page.evaluate(() => window.stanceViewer.showFrame(0));
    const end = await page.evaluate((k) => window.stanceViewer.showFrame(k), frames - 1);
    check(end.frame === frames - 1, `the last frame is shown (got ${end.frame})`);
    check(first.firstShape.some((x, i) => Math.abs(x - end.firstShape[i]) > 1e-6), 'frames move the robot');
    await page.locator('#time').fill('0');
    check(await page.evaluate(() => window.stanceViewer.summary().frame) === 0, 'the time slider shows its frame');
    await page.click('#play-motion');
    await page.waitForFunction((k) => window.stanceViewer.summary().frame >= k, Math.min(1, frames - 1), { timeout: 10000 });
    await page.click('#play-motion');
    check((await page.textContent('#time-label')).startsWith('t '), 'the time label shows the time');
    console.log(`motion: ${frames} frames played`);
  } else {
    check(!(await page.isVisible('#time')), 'no time slider without a motion');
  }

  // The filmstrip mode draws every 2nd node into one canvas.
  await page.goto(`${url}#filmstrip=2&columns=4&tile_width=200&tile_height=250`);
  await page.reload();
  await page.waitForFunction(() => window.stanceViewer && window.stanceViewer.ready, null, { timeout: 30000 });
  const strip = await page.evaluate(() => window.stanceViewer.filmstrip);
  check(strip && strip.nodes[0] === 0 && strip.nodes[strip.nodes.length - 1] === count - 1, 'filmstrip tiles');
  await page.screenshot({ path: `${shotDir}/filmstrip.png`, fullPage: true });

  check(errors.length === 0, `no console error (got: ${errors.join(' | ')})`);
} finally {
  await browser.close();
}
console.log(`${checks - failures} passed, ${failures} failed`);
process.exit(failures === 0 ? 0 : 1);

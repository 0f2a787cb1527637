import { spawn } from 'node:child_process';
import readline from 'node:readline';
import { chromium } from 'playwright-core';
const bin = process.env.SITSTAND_BIN;
const child = spawn(bin, ['serve', '--port', '0', '--pose-assets', process.env.POSE], { stdio: ['ignore', 'pipe', 'inherit'] });
const url = await new Promise((res) => readline.createInterface({ input: child.stdout }).once('line', (l) => res(/http:\/\/\S+\//.exec(l)[0].replace(/\/$/, ''))));
const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', headless: true,
  args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist'] });
const page = await browser.newPage();
page.on('console', (m) => console.log('console', m.type(), m.text()));
page.on('pageerror', (e) => console.log('pageerror', String(e)));
await page.goto(url + '/recording');
await page.selectOption('#video-rate', process.env.RATE || '5');
await page.selectOption('#video-model', process.env.MODEL || '1');
await page.setInputFiles('#video', '/work/shared/data/videos/side_5xsts/five_times_sit_to_stand_left_side.mp4');
await page.click('#analyse-video');
const t0 = Date.now();
const limit = Number(process.env.FRAMES || 20);
while (true) {
  await page.waitForTimeout(5000);
  const s = await page.evaluate(() => ({ state: document.querySelector('#video-form').dataset.state, status: document.querySelector('#pose-status').textContent, n: window.sitstandVideo.keypoints() ? window.sitstandVideo.keypoints().frames.length : 0, st: window.sitstandVideo.stats() }));
  console.log(((Date.now() - t0) / 1000).toFixed(0), s.state, s.status);
  if (s.state !== 'pose' || s.n >= limit) { console.log(JSON.stringify({ ...s.st, quality: undefined, frames_done: s.n })); break; }
}
console.log('error box:', await page.locator('#video-error').innerText());
const fs = await import('node:fs');
fs.writeFileSync('/tmp/probe/kp-' + (process.env.RATE || '5') + '-' + (process.env.MODEL || '1') + '.json', JSON.stringify(await page.evaluate(() => window.sitstandVideo.keypoints())));
fs.writeFileSync('/tmp/probe/stats-' + (process.env.RATE || '5') + '-' + (process.env.MODEL || '1') + '.json', JSON.stringify(await page.evaluate(() => window.sitstandVideo.stats())));
await page.screenshot({ path: '/tmp/probe/shot.png', fullPage: false });
await browser.close(); child.kill('SIGINT');

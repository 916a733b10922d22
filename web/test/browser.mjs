// What the viewer's browser tests (viewer.test.mjs, watch.test.mjs) share: Debian's Chromium,
// headless (WebGL through SwiftShader, nothing fetched in the background), and the page's summary
// polled until it shows what a test waits for.
import assert from 'node:assert/strict';
import { chromium } from 'playwright-core';

export function launchChromium() {
  return chromium.launch({
    executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
    headless: true,
    args: ['--no-sandbox', '--disable-gpu', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--disable-quic', '--no-first-run',
      '--disable-background-networking', '--disable-component-update', '--disable-sync'],
  });
}

export const summary = (page) => page.evaluate(() => window.sweepwatch.summary());

// Polls the page's summary until `pred` holds; on timeout fails with the last summary seen.
export async function waitForSummary(page, pred, what, timeoutMs) {
  const deadline = Date.now() + timeoutMs;
  let s = null;
  while (Date.now() < deadline) {
    s = await summary(page);
    if (pred(s)) return s;
    await new Promise((r) => setTimeout(r, 250));
  }
  assert.fail(`timed out after ${timeoutMs} ms waiting for ${what}; last summary: ${JSON.stringify(s)}`);
}

#!/usr/bin/env node
// A PNG of a report page as headless Chromium draws it (the README's figure).
//   node scripts/report_screenshot.mjs PAGE.html OUT.png [WIDTH] [HEIGHT]
// The whole page when HEIGHT is left out, else its top WIDTH x HEIGHT pixels.
import { launch, openReport } from "./report_browser.mjs";

const [file, out, width = "1400", height] = process.argv.slice(2);
if (!file || !out) {
  console.error("usage: node scripts/report_screenshot.mjs PAGE.html OUT.png [WIDTH] [HEIGHT]");
  process.exit(2);
}
const browser = await launch();
try {
  const { page, problems } = await openReport(browser, file, { width: Number(width), height: Number(height || 900) });
  for (const p of problems) console.error("report_screenshot: " + p);
  await page.screenshot({ path: out, fullPage: !height });
  console.log(`report_screenshot: wrote ${out}`);
  if (problems.length) process.exitCode = 1;
} finally {
  await browser.close();
}

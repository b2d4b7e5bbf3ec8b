// Headless Chromium (Debian's) for the report pages, through playwright-core: the flags this
// machine needs (no sandbox, no GPU, nothing fetched in the background) and WebGL through
// SwiftShader, the CPU renderer, so the 3D view draws without a GPU. A fresh profile each time
// (playwright takes it as launchPersistentContext's folder, not as --user-data-dir).
import { chromium } from "playwright-core";
import fs from "node:fs";
import os from "node:os";
import path from "node:path";

export const CHROMIUM = process.env.DC_CHROMIUM || "/usr/bin/chromium";

export const CHROMIUM_ARGS = [
  "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
  "--disable-background-networking", "--disable-component-update", "--disable-sync",
  "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
];

// A browser context with its own fresh profile, removed again by its close().
export async function launch() {
  const profile = fs.mkdtempSync(path.join(os.tmpdir(), "dc-chromium-"));
  const context = await chromium.launchPersistentContext(profile, {
    executablePath: CHROMIUM, args: CHROMIUM_ARGS, headless: true,
  });
  const close = context.close.bind(context);
  context.close = async () => {
    await close();
    fs.rmSync(profile, { recursive: true, force: true });
  };
  return context;
}

// Opens a page file and waits until it says it is built; returns the page and what went wrong
// on the way (console errors, uncaught exceptions, any request that left the file).
export async function openReport(context, file, viewport = { width: 1400, height: 900 }) {
  const page = await context.newPage();
  await page.setViewportSize(viewport);
  const problems = [];
  page.on("console", (m) => { if (m.type() === "error") problems.push("console error: " + m.text()); });
  page.on("pageerror", (e) => problems.push("page error: " + e.message));
  const url = "file://" + path.resolve(file);
  await page.route("**/*", (route) => {
    if (route.request().url() === url) return route.continue();
    problems.push("request outside the page: " + route.request().url());
    return route.abort();
  });
  await page.goto(url);
  try {
    await page.waitForFunction(() => window.dcReport && window.dcReport.ready, null, { timeout: 20000 });
  } catch (e) {
    problems.push("the page never said it was ready");
  }
  return { page, problems };
}

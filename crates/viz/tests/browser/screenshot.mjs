// Whole-page screenshots of a firepath report.html at several widths (docs/make-screenshots.sh).
// Usage: node screenshot.mjs REPORT.html OUT_PREFIX [WIDTH ...]  → OUT_PREFIX-WIDTH.png
import { chromium } from "playwright-core";
import { pathToFileURL } from "node:url";

const [html, prefix, ...widths] = process.argv.slice(2);
if (!html || !prefix) {
  console.error("usage: node screenshot.mjs REPORT.html OUT_PREFIX [WIDTH ...]");
  process.exit(2);
}
const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM || "/usr/bin/chromium",
  args: ["--no-sandbox", "--enable-unsafe-swiftshader", "--use-angle=swiftshader", "--headless", "--no-first-run"],
});
try {
  for (const w of (widths.length ? widths : ["800", "1600"]).map(Number)) {
    const page = await browser.newPage({ viewport: { width: w, height: 900 } });
    await page.goto(pathToFileURL(html).href, { waitUntil: "load", timeout: 180000 });
    await page.waitForSelector("body[data-ready='1'], #status:not(:empty)", { timeout: 180000 });
    const status = await page.$eval("#status", (e) => e.textContent);
    if (status) throw new Error(`the page reported: ${status}`);
    const overflow = await page.evaluate(() => document.documentElement.scrollWidth - window.innerWidth);
    if (overflow > 0) throw new Error(`${w} px: the page is ${overflow} px too wide`);
    await page.screenshot({ path: `${prefix}-${w}.png`, fullPage: true });
    console.log(`${prefix}-${w}.png`);
    await page.close();
  }
} finally {
  await browser.close();
}

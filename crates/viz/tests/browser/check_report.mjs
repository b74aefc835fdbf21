// Opens a firepath report.html in headless Chromium and prints one JSON line describing what
// rendered: console errors, trace names/types, whether the 3-D scene has a live WebGL context,
// the result of clicking a Pareto-front point, and where the scene screenshot was saved.
// Usage: node check_report.mjs REPORT.html SCREENSHOT.png
import { chromium } from "playwright-core";
import { pathToFileURL } from "node:url";

const [html, shot] = process.argv.slice(2);
if (!html || !shot) {
  console.error("usage: node check_report.mjs REPORT.html SCREENSHOT.png");
  process.exit(2);
}
const exe = process.env.CHROMIUM || "/usr/bin/chromium";
const browser = await chromium.launch({
  executablePath: exe,
  args: [
    "--no-sandbox", "--enable-unsafe-swiftshader", "--use-angle=swiftshader", "--headless",
    "--disable-gpu-sandbox", "--disable-background-networking", "--disable-component-update",
    "--no-first-run",
    // Not --disable-gpu-compositing: it renders the 3-D scene 3-4x faster here, but its
    // per-frame WebGL readback prints "GL Driver Message ... GPU stall due to ReadPixels"
    // warnings, and the test accepts no console warning but plotly's known Canvas2D one.
  ],
});
const t0 = Date.now();
let phase = "load";
const result = { console_errors: [], console_warnings: [], page_errors: [], requests_outside: [] };
try {
  const page = await browser.newPage({ viewport: { width: 1000, height: 760 } });
  page.on("console", (m) => {
    if (m.type() === "error") result.console_errors.push(m.text());
    if (m.type() === "warning") result.console_warnings.push({ phase, text: m.text() });
  });
  page.on("pageerror", (e) => result.page_errors.push(String(e)));
  // The page must be self-contained: any request other than the file itself is a failure.
  const url = pathToFileURL(html).href;
  page.on("request", (r) => { if (r.url() !== url && !r.url().startsWith("data:")) result.requests_outside.push(r.url()); });
  result.t_launch_ms = Date.now() - t0;
  await page.goto(url, { waitUntil: "load" });
  result.t_load_ms = Date.now() - t0;
  await page.waitForSelector("body[data-ready='1'], #status:not(:empty)", { timeout: 30000 });
  result.t_ready_ms = Date.now() - t0;
  result.status_text = await page.$eval("#status", (e) => e.textContent);
  result.page_timings = await page.evaluate(() => window.firepath && window.firepath.timings);
  Object.assign(result, await page.evaluate(() => {
    const gd = document.getElementById("scene3d");
    const traces = (gd.data || []).map((t) => ({ name: t.name, type: t.type, n: t.x ? t.x.length : 0 }));
    const scene = gd._fullLayout && gd._fullLayout.scene && gd._fullLayout.scene._scene;
    const gl = scene && scene.glplot && scene.glplot.gl;
    const live = !!gl && typeof gl.isContextLost === "function" && !gl.isContextLost();
    const fronts = Array.from(document.querySelectorAll(".fplot")).map((d) => (d.data || []).map((t) => ({ name: t.name, type: t.type, n: t.x.length })));
    return {
      traces,
      webgl_live: live,
      webgl_kind: gl ? Object.prototype.toString.call(gl) : null,
      drawing_buffer: gl ? [gl.drawingBufferWidth, gl.drawingBufferHeight] : null,
      canvases: gd.querySelectorAll("canvas").length,
      webgl_unsupported_text: document.body.innerText.includes("WebGL is not supported"),
      fronts,
      table_rows: document.querySelectorAll("#summary tbody tr").length,
    };
  }));
  phase = "click";
  // Click linkage: emit a plotly click on UAV 1's front for solution 2 and read the highlight.
  result.click = await page.evaluate(async () => {
    const f = window.firepath;
    const div = document.getElementById("front-0");
    div.emit("plotly_click", { points: [{ customdata: 2 }] });
    await new Promise((r) => setTimeout(r, 300));
    const gd = document.getElementById("scene3d");
    const label = f.data.path_sets[0].uav_label;
    const hl = gd.data[f.highlightTrace[label]];
    const want = f.data.path_sets[0].paths[2];
    const same = hl.x.length === want.length && want.every((q, k) => hl.x[k] === q[0] && hl.y[k] === q[1] && hl.z[k] === q[2]);
    return { highlight_matches: same, detail: document.getElementById("selection").textContent };
  });
  phase = "screenshot";
  await (await page.$("#scene3d")).screenshot({ path: shot });
  result.screenshot = shot;
  result.t_total_ms = Date.now() - t0;
} finally {
  await browser.close();
}
console.log(JSON.stringify(result));

// Opens a firepath report.html in headless Chromium and prints one JSON line describing what
// rendered: console errors, trace names/types/colours, threat column tops against the paths,
// whether the 3-D scene has a live WebGL context, the result of clicking a Pareto-front point
// and a parallel-coordinates line, the detail panel, the downloaded .plan / .waypoints of the
// clicked member, the layout at 800 px (horizontal overflow, legend against the scene), and
// where the scene screenshot was saved.
// Usage: node check_report.mjs REPORT.html SCREENSHOT.png [PAGE_SHOTS_DIR]
// With PAGE_SHOTS_DIR, whole-page screenshots report-800.png and report-1600.png go there.
import { chromium } from "playwright-core";
import { pathToFileURL } from "node:url";

import { readFile } from "node:fs/promises";
import { join } from "node:path";

const [html, shot, pageShots] = process.argv.slice(2);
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
  const page = await browser.newPage({ viewport: { width: 1000, height: 760 }, acceptDownloads: true });
  page.on("console", (m) => {
    if (m.type() === "error") result.console_errors.push(m.text());
    if (m.type() === "warning") result.console_warnings.push({ phase, text: m.text() });
  });
  page.on("pageerror", (e) => result.page_errors.push(String(e)));
  // The page must be self-contained: any request other than the file itself is a failure.
  const url = pathToFileURL(html).href;
  page.on("request", (r) => { if (r.url() !== url && !r.url().startsWith("data:")) result.requests_outside.push(r.url()); });
  result.t_launch_ms = Date.now() - t0;
  await page.goto(url, { waitUntil: "load", timeout: 180000 });
  result.t_load_ms = Date.now() - t0;
  await page.waitForSelector("body[data-ready='1'], #status:not(:empty)", { timeout: 180000 });
  result.t_ready_ms = Date.now() - t0;
  result.status_text = await page.$eval("#status", (e) => e.textContent);
  result.page_timings = await page.evaluate(() => window.firepath && window.firepath.timings);
  Object.assign(result, await page.evaluate(() => {
    const gd = document.getElementById("scene3d");
    const colourOf = (t) => {
      if (t.type === "surface") return null;
      if (t.type === "mesh3d") return t.color;
      if (t.type === "cone") return t.colorscale[0][1];
      if (t.mode === "text") return null;
      return t.line && t.line.color;
    };
    const traces = (gd.data || []).map((t) => ({ name: t.name, type: t.type, n: t.x ? t.x.length : 0, colour: colourOf(t) }));
    const zs = (t) => (t.z || []).filter((v) => v !== null && v !== undefined);
    const mesh = (gd.data || []).find((t) => t.type === "mesh3d");
    const pathZ = (gd.data || []).filter((t) => t.type === "scatter3d" && t.name.startsWith("UAV")).flatMap(zs);
    const pathSetZ = window.firepath.data.path_sets.flatMap((ps) => ps.paths.flat().map((q) => q[2]));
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
      threat_top: mesh ? Math.max(...zs(mesh)) : null,
      path_top: Math.max(...pathZ, ...pathSetZ),
      zaxis_top: gd._fullLayout.scene.zaxis.range[1],
      parcoords: Array.from(document.querySelectorAll(".pc")).map((d) => ({
        id: d.id,
        lines: d.querySelectorAll("polyline.pc-line").length,
        infeasible: d.querySelectorAll("polyline.pc-line.infeasible").length,
        chosen: d.querySelectorAll("polyline.pc-line.chosen").length,
        names: Array.from(d.querySelectorAll("text.pc-name")).map((t) => t.textContent),
      })),
      default_axes: Array.from(document.querySelectorAll(".front .controls")).map((c) => Array.from(c.querySelectorAll("select")).map((s) => s.options[s.selectedIndex].textContent)),
      front_hover: document.getElementById("front-0").data[0].hovertemplate,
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
  // Parallel coordinates: click UAV 1's line of solution 5 (feasible), then download it.
  result.pc_click = await page.evaluate(async () => {
    const f = window.firepath;
    const line = document.querySelector("#parcoords-0 polyline[data-k='5']");
    line.dispatchEvent(new MouseEvent("click", { bubbles: true }));
    await new Promise((r) => setTimeout(r, 300));
    const gd = document.getElementById("scene3d");
    const hl = gd.data[f.highlightTrace[f.data.path_sets[0].uav_label]];
    const want = f.data.path_sets[0].paths[5];
    const detail = document.getElementById("selection");
    return {
      highlight_matches: hl.x.length === want.length && want.every((q, k) => hl.x[k] === q[0] && hl.y[k] === q[1]),
      selected_class: line.classList.contains("selected"),
      detail: detail.textContent,
      fields: Array.from(detail.querySelectorAll("dt")).map((d) => d.textContent),
      constraints: Array.from(detail.querySelectorAll(".constraints li")).map((d) => d.textContent),
      plan_enabled: !document.getElementById("download-plan").disabled,
    };
  });
  phase = "download";
  for (const [id, key] of [["download-plan", "plan"], ["download-waypoints", "waypoints"], ["download-kml", "kml"]]) {
    const [dl] = await Promise.all([page.waitForEvent("download", { timeout: 10000 }), page.click("#" + id)]);
    result["download_" + key] = { name: dl.suggestedFilename(), text: await readFile(await dl.path(), "utf8") };
  }
  // An infeasible member (solution 3) is not offered as a mission.
  result.infeasible_buttons = await page.evaluate(async () => {
    await window.firepath.select(0, 3);
    return { plan_disabled: document.getElementById("download-plan").disabled, detail: document.getElementById("selection").textContent };
  });
  phase = "layout";
  const layoutAt = async (width) => {
    await page.setViewportSize({ width, height: 900 });
    // Let plotly's responsive resize finish (slow on a loaded machine) before measuring.
    await page.evaluate(() => Promise.all(Array.from(document.querySelectorAll(".js-plotly-plot")).map((d) => Plotly.Plots.resize(d))));
    await new Promise((r) => setTimeout(r, 300));
    return page.evaluate(() => {
      const gd = document.getElementById("scene3d");
      const legend = gd.querySelector(".legend");
      const sceneBox = gd.querySelector(".gl-container > div") || gd.querySelector(".gl-container");
      const rect = (e) => { if (!e) return null; const r = e.getBoundingClientRect(); return { top: r.top, bottom: r.bottom, left: r.left, right: r.right }; };
      const table = document.getElementById("summary");
      return {
        inner_width: window.innerWidth,
        scroll_width: document.documentElement.scrollWidth,
        body_scroll_width: document.body.scrollWidth,
        legend: rect(legend), scene: rect(sceneBox), div: rect(gd),
        table_width: table ? table.getBoundingClientRect().width : 0,
        parcoords_width: document.querySelector("svg.parcoords").getBoundingClientRect().width,
      };
    });
  };
  result.layout_800 = await layoutAt(800);
  if (pageShots) { await page.screenshot({ path: join(pageShots, "report-800.png"), fullPage: true }); }
  result.layout_1600 = await layoutAt(1600);
  if (pageShots) { await page.screenshot({ path: join(pageShots, "report-1600.png"), fullPage: true }); }
  await page.setViewportSize({ width: 1000, height: 760 });
  await new Promise((r) => setTimeout(r, 500));
  phase = "screenshot";
  await (await page.$("#scene3d")).screenshot({ path: shot });
  result.screenshot = shot;
  result.t_total_ms = Date.now() - t0;
} finally {
  await browser.close();
}
console.log(JSON.stringify(result));

// firepath interactive report: builds the 3-D scene and the Pareto fronts from the embedded
// JSON (element #firepath-data) with the embedded plotly.js, and links front points to paths.
(function () {
  "use strict";
  var status = document.getElementById("status");
  function fail(e) {
    status.textContent = "Error: " + (e && e.message ? e.message : e);
    console.error(e);
  }
  var timings = { script_start_ms: performance.now() };
  var D;
  try {
    D = JSON.parse(document.getElementById("firepath-data").textContent);
  } catch (e) { fail(e); return; }

  var PALETTE = D.palette;
  function col(i) { var c = PALETTE[i % PALETTE.length]; return "rgb(" + c[0] + "," + c[1] + "," + c[2] + ")"; }
  var T = D.terrain;
  var zMin = Infinity, zMax = -Infinity;
  T.z_m.forEach(function (row) { row.forEach(function (v) { if (v !== null) { zMin = Math.min(zMin, v); zMax = Math.max(zMax, v); } }); });
  var top = zMax;
  D.paths.forEach(function (p) { p.points.forEach(function (q) { top = Math.max(top, q[2]); }); });
  D.threats.forEach(function (t) { top = Math.max(top, t.height_m); });

  var traces = [];
  traces.push({
    type: "surface", name: "terrain", x: T.x_m, y: T.y_m, z: T.z_m,
    colorscale: D.terrain_colorscale, cmin: zMin, cmax: zMax, showlegend: true,
    colorbar: { title: { text: "ground height (m)", side: "right" }, len: 0.6, thickness: 16 },
    lighting: { ambient: 0.55, diffuse: 0.8, roughness: 0.9, specular: 0.05 },
    contours: { z: { show: false } },
    hovertemplate: "x %{x:.0f} m<br>y %{y:.0f} m<br>ground %{z:.1f} m<extra>terrain</extra>"
  });
  var red = "rgb(205,30,30)";
  // All threat columns in one mesh3d (one trace keeps WebGL set-up cheap), top rings in one
  // line trace split by nulls. Each column: bottom ring, top ring, top centre.
  var SIDES = 40, mesh = { x: [], y: [], z: [], i: [], j: [], k: [], text: [] }, rings = { x: [], y: [], z: [] };
  D.threats.forEach(function (t, k) {
    var base = mesh.x.length, label = "threat T" + (k + 1) + " (radius " + t.radius_m + " m)";
    for (var level = 0; level < 2; level++) {
      for (var s = 0; s < SIDES; s++) {
        var a = 2 * Math.PI * s / SIDES;
        mesh.x.push(t.center_x_m + t.radius_m * Math.cos(a));
        mesh.y.push(t.center_y_m + t.radius_m * Math.sin(a));
        mesh.z.push(level === 0 ? zMin : t.height_m);
        mesh.text.push(label);
      }
    }
    mesh.x.push(t.center_x_m); mesh.y.push(t.center_y_m); mesh.z.push(t.height_m); mesh.text.push(label);
    for (var q = 0; q < SIDES; q++) {
      var b0 = base + q, b1 = base + (q + 1) % SIDES, t0 = b0 + SIDES, t1 = b1 + SIDES;
      mesh.i.push(b0, b1, t0); mesh.j.push(b1, t1, t1); mesh.k.push(t0, t0, base + 2 * SIDES);
      rings.x.push(mesh.x[t0]); rings.y.push(mesh.y[t0]); rings.z.push(t.height_m);
    }
    rings.x.push(mesh.x[base + SIDES], null); rings.y.push(mesh.y[base + SIDES], null); rings.z.push(t.height_m, null);
  });
  if (D.threats.length) {
    traces.push({
      type: "mesh3d", name: "threats (" + D.threats.length + " no-fly columns)", showlegend: true,
      x: mesh.x, y: mesh.y, z: mesh.z, i: mesh.i, j: mesh.j, k: mesh.k, text: mesh.text,
      color: red, opacity: 0.35, flatshading: true, hovertemplate: "%{text}<extra></extra>"
    });
    traces.push({
      type: "scatter3d", mode: "lines", name: "threat tops", showlegend: false,
      x: rings.x, y: rings.y, z: rings.z, line: { color: red, width: 4 }, hoverinfo: "skip"
    });
  }
  // Wind (spec §3, F5): one cone per region at its centre, pointing where the air moves, above
  // the highest ground; the hover gives the speed and the compass bearing it blows toward.
  if (D.wind && D.wind.vectors.length) {
    var WG = D.wind, cone = { x: [], y: [], z: [], u: [], v: [], w: [], text: [] };
    var zWind = zMax + 0.5 * Math.max(top - zMax, 40);
    top = Math.max(top, zWind);
    for (var wr = 0; wr < WG.rows; wr++) {
      for (var wc = 0; wc < WG.cols; wc++) {
        var wv = WG.vectors[wr * WG.cols + wc];
        var speed = Math.sqrt(wv.east_mps * wv.east_mps + wv.north_mps * wv.north_mps);
        var toward = (Math.atan2(wv.east_mps, wv.north_mps) * 180 / Math.PI + 360) % 360;
        cone.x.push((wc + 0.5) * T.width_m / WG.cols);
        cone.y.push(T.height_m - (wr + 0.5) * T.height_m / WG.rows); // region row 1 is north
        cone.z.push(zWind);
        cone.u.push(wv.east_mps); cone.v.push(wv.north_mps); cone.w.push(0);
        cone.text.push("wind region " + (wr + 1) + "," + (wc + 1) + ": " + speed.toFixed(1) +
          " m/s toward " + toward.toFixed(0) + "°");
      }
    }
    var blue = "rgb(40,90,200)";
    traces.push({
      type: "cone", name: "wind (" + WG.vectors.length + " regions)", showlegend: true, showscale: false,
      x: cone.x, y: cone.y, z: cone.z, u: cone.u, v: cone.v, w: cone.w, text: cone.text,
      // "scaled": sizes relative to the spacing of the region centres and the strongest wind.
      anchor: "center", sizemode: "scaled", sizeref: 0.2, opacity: 0.8,
      colorscale: [[0, blue], [1, blue]],
      hovertemplate: "%{text}<extra></extra>"
    });
  }
  var pathTrace = {}, setTrace = {}, highlightTrace = {};
  function pathXYZ(points) {
    return { x: points.map(function (q) { return q[0]; }), y: points.map(function (q) { return q[1]; }), z: points.map(function (q) { return q[2]; }) };
  }
  D.paths.forEach(function (p, i) {
    var c = pathXYZ(p.points), n = p.points.length;
    pathTrace[p.label] = traces.length;
    traces.push({
      type: "scatter3d", mode: "lines+markers", name: p.label, x: c.x, y: c.y, z: c.z,
      line: { color: col(i), width: 7 },
      marker: {
        color: col(i), size: p.points.map(function (_, k) { return k === 0 || k === n - 1 ? 7 : 3; }),
        symbol: p.points.map(function (_, k) { return k === n - 1 ? "diamond" : "circle"; })
      },
      hovertemplate: p.label + "<br>x %{x:.0f} m, y %{y:.0f} m<br>altitude %{z:.1f} m<extra></extra>"
    });
  });
  D.path_sets.forEach(function (ps, u) {
    var xs = [], ys = [], zs = [];
    ps.paths.forEach(function (p) { p.forEach(function (q) { xs.push(q[0]); ys.push(q[1]); zs.push(q[2]); }); xs.push(null); ys.push(null); zs.push(null); });
    setTrace[ps.uav_label] = traces.length;
    traces.push({
      type: "scatter3d", mode: "lines", name: ps.uav_label + " — Pareto set (" + ps.paths.length + ")",
      x: xs, y: ys, z: zs, line: { color: col(u), width: 2 }, opacity: 0.35, visible: "legendonly", hoverinfo: "skip"
    });
    // Empty until a front point is clicked, so the chosen path keeps its UAV colour.
    highlightTrace[ps.uav_label] = traces.length;
    traces.push({
      type: "scatter3d", mode: "lines", name: ps.uav_label + " — selected", x: [], y: [], z: [],
      line: { color: "rgb(255,190,0)", width: 11 }, opacity: 0.9,
      hovertemplate: ps.uav_label + " selected solution<extra></extra>"
    });
  });
  var W = T.width_m, H = T.height_m;
  var layout3d = {
    margin: { l: 0, r: 0, t: 10, b: 0 },
    legend: { x: 0.01, y: 0.99, bgcolor: "rgba(255,255,255,0.8)" },
    scene: {
      xaxis: { title: { text: "x east (m)" }, range: [0, W] },
      yaxis: { title: { text: "y north (m)" }, range: [0, H] },
      zaxis: { title: { text: "altitude (m)" }, range: [zMin - 0.02 * (top - zMin), top + 0.05 * (top - zMin)] },
      aspectmode: "manual", aspectratio: { x: W >= H ? 1 : W / H, y: W >= H ? H / W : 1, z: 0.45 },
      camera: { eye: { x: 0.95, y: -1.25, z: 0.75 } }
    }
  };
  var sceneDiv = document.getElementById("scene3d");

  // Fronts: one scatter per UAV, axes chosen with two selectors.
  var names = D.objective_names;
  var fronts = [];
  var detail = document.getElementById("selection");
  function fmt(v) { return Math.abs(v) >= 100 ? v.toFixed(1) : v.toPrecision(4); }
  function frontTraces(ps, u, ix, iy, sel) {
    var feas = [], infeas = [];
    ps.objectives.forEach(function (o, k) { (ps.feasible.length === 0 || ps.feasible[k] ? feas : infeas).push(k); });
    function tr(idx, name, marker) {
      return {
        type: "scatter", mode: "markers", name: name, customdata: idx,
        x: idx.map(function (k) { return ps.objectives[k][ix]; }), y: idx.map(function (k) { return ps.objectives[k][iy]; }),
        marker: marker, hovertemplate: "solution %{customdata}<br>%{x:.4g}, %{y:.4g}<extra></extra>"
      };
    }
    return [
      tr(feas, "feasible", { color: col(u), size: 8, opacity: 0.75 }),
      tr(infeas, "infeasible", { color: "rgb(120,120,120)", size: 8, symbol: "x" }),
      tr([ps.chosen], "chosen", { color: "rgb(220,20,20)", size: 14, symbol: "diamond", line: { color: "#000", width: 1 } }),
      // Open symbols are stroked in marker.color.
      tr([sel], "selected", { color: "rgb(255,160,0)", size: 20, symbol: "circle-open", line: { width: 3 } })
    ];
  }
  function frontLayout(ix, iy) {
    return {
      margin: { l: 70, r: 10, t: 10, b: 55 }, legend: { orientation: "h", y: 1.08 },
      xaxis: { title: { text: names[ix] }, zeroline: false }, yaxis: { title: { text: names[iy] }, zeroline: false },
      hovermode: "closest"
    };
  }
  function select(u, k) {
    var f = fronts[u], ps = D.path_sets[u];
    if (!f || k < 0 || k >= ps.paths.length) { return Promise.reject(new Error("no solution " + k + " for UAV " + u)); }
    f.selected = k;
    var c = pathXYZ(ps.paths[k]);
    var lines = names.map(function (n, i) { return n + " = " + fmt(ps.objectives[k][i]); });
    var feasible = ps.feasible.length === 0 || ps.feasible[k];
    detail.innerHTML = "";
    var b = document.createElement("b");
    b.textContent = ps.uav_label + ", solution " + k + (k === ps.chosen ? " (chosen)" : "") + (feasible ? "" : " — infeasible") + ": ";
    detail.appendChild(b);
    detail.appendChild(document.createTextNode(lines.join("; ")));
    return Promise.all([
      Plotly.restyle(sceneDiv, { x: [c.x], y: [c.y], z: [c.z] }, [highlightTrace[ps.uav_label]]),
      Plotly.restyle(f.div, { x: [[ps.objectives[k][f.ix]]], y: [[ps.objectives[k][f.iy]]], customdata: [[k]] }, [3])
    ]);
  }

  timings.data_ms = performance.now();
  Plotly.newPlot(sceneDiv, traces, layout3d, { responsive: true, displaylogo: false }).then(function () {
    timings.scene_ms = performance.now();
    var list = document.getElementById("front-list");
    var jobs = D.path_sets.map(function (ps, u) {
      var box = document.createElement("div"); box.className = "front";
      var h = document.createElement("div"); h.className = "controls";
      var title = document.createElement("b"); title.textContent = ps.uav_label + " "; h.appendChild(title);
      function picker(label, init) {
        var s = document.createElement("select");
        names.forEach(function (n, i) { var o = document.createElement("option"); o.value = i; o.textContent = n; if (i === init) { o.selected = true; } s.appendChild(o); });
        h.appendChild(document.createTextNode(label)); h.appendChild(s); return s;
      }
      var sx = picker("x:", 0), sy = picker("y:", Math.min(1, names.length - 1));
      var div = document.createElement("div"); div.className = "fplot"; div.id = "front-" + u;
      box.appendChild(h); box.appendChild(div); list.appendChild(box);
      var f = { div: div, ix: 0, iy: Math.min(1, names.length - 1), selected: ps.chosen };
      fronts[u] = f;
      function redraw() {
        f.ix = +sx.value; f.iy = +sy.value;
        return Plotly.react(div, frontTraces(ps, u, f.ix, f.iy, f.selected), frontLayout(f.ix, f.iy), { displaylogo: false, responsive: true });
      }
      sx.addEventListener("change", redraw); sy.addEventListener("change", redraw);
      // Plotted only once every box is in the page, so each gets its final width.
      return function () {
        return redraw().then(function () {
          div.on("plotly_click", function (ev) {
            if (ev && ev.points && ev.points.length) { select(u, ev.points[0].customdata).catch(fail); }
          });
        });
      };
    });
    return Promise.all(jobs.map(function (plot) { return plot(); }));
  }).then(function () {
    timings.fronts_ms = performance.now();
    window.firepath = { timings: timings, data: D, select: select, fronts: fronts, highlightTrace: highlightTrace, pathTrace: pathTrace, setTrace: setTrace };
    document.body.setAttribute("data-ready", "1");
  }).catch(fail);
})();

// firepath interactive report: builds the 3-D scene, the Pareto fronts (2-D scatter and
// parallel coordinates) and the detail panel from the embedded JSON (element #firepath-data)
// with the embedded plotly.js; a clicked member can be downloaded as a mission file.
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

  var PALETTE = D.palette, K = D.colors;
  function col(i) { var c = PALETTE[i % PALETTE.length]; return "rgb(" + c[0] + "," + c[1] + "," + c[2] + ")"; }
  var T = D.terrain;
  var zMin = Infinity, zMax = -Infinity;
  T.z_m.forEach(function (row) { row.forEach(function (v) { if (v !== null) { zMin = Math.min(zMin, v); zMax = Math.max(zMax, v); } }); });
  // Highest point of any path drawn (chosen paths and every Pareto-set member).
  var pathTop = zMax;
  D.paths.forEach(function (p) { p.points.forEach(function (q) { pathTop = Math.max(pathTop, q[2]); }); });
  D.path_sets.forEach(function (ps) { ps.paths.forEach(function (p) { p.forEach(function (q) { pathTop = Math.max(pathTop, q[2]); }); }); });
  var span = Math.max(pathTop - zMin, 1);
  var zWind = zMax + 0.5 * Math.max(pathTop - zMax, 40);
  // The top of the view: above every path and the wind cones; threat columns reach it (the
  // model's columns are unbounded in height).
  var zTop = Math.max(pathTop, zWind) + 0.08 * span;
  var zBottom = zMin - 0.02 * span;

  var traces = [];
  traces.push({
    type: "surface", name: "terrain", x: T.x_m, y: T.y_m, z: T.z_m,
    colorscale: D.terrain_colorscale, cmin: zMin, cmax: zMax, showlegend: true,
    colorbar: { title: { text: "ground (m)", side: "right" }, len: 0.55, thickness: 12, x: 1.0, xpad: 4 },
    lighting: { ambient: 0.55, diffuse: 0.8, roughness: 0.9, specular: 0.05 },
    contours: { z: { show: false } },
    hovertemplate: "x %{x:.0f} m<br>y %{y:.0f} m<br>ground %{z:.1f} m<extra>terrain</extra>"
  });
  // All threat columns in one mesh3d (one trace keeps WebGL set-up cheap), top rings in one
  // line trace split by nulls. Each column: bottom ring, top ring, top centre.
  var SIDES = 40, mesh = { x: [], y: [], z: [], i: [], j: [], k: [], text: [] }, rings = { x: [], y: [], z: [] };
  var safety = { x: [], y: [], z: [], text: [] }, labels = { x: [], y: [], z: [], text: [] };
  D.threats.forEach(function (t, k) {
    var base = mesh.x.length, label = "threat T" + (k + 1) + ": no-fly column, radius " + t.radius_m.toFixed(0) + " m";
    for (var level = 0; level < 2; level++) {
      for (var s = 0; s < SIDES; s++) {
        var a = 2 * Math.PI * s / SIDES;
        mesh.x.push(t.center_x_m + t.radius_m * Math.cos(a));
        mesh.y.push(t.center_y_m + t.radius_m * Math.sin(a));
        mesh.z.push(level === 0 ? zBottom : zTop);
        mesh.text.push(label);
      }
    }
    mesh.x.push(t.center_x_m); mesh.y.push(t.center_y_m); mesh.z.push(zTop); mesh.text.push(label);
    for (var q = 0; q < SIDES; q++) {
      var b0 = base + q, b1 = base + (q + 1) % SIDES, t0 = b0 + SIDES, t1 = b1 + SIDES;
      mesh.i.push(b0, b1, t0); mesh.j.push(b1, t1, t1); mesh.k.push(t0, t0, base + 2 * SIDES);
      rings.x.push(mesh.x[t0]); rings.y.push(mesh.y[t0]); rings.z.push(zTop);
    }
    rings.x.push(mesh.x[base + SIDES], null); rings.y.push(mesh.y[base + SIDES], null); rings.z.push(zTop, null);
    labels.x.push(t.center_x_m); labels.y.push(t.center_y_m); labels.z.push(zTop); labels.text.push("T" + (k + 1));
    if (t.margin_m > 0) {
      // The safety ring R + D + S at four heights from the highest ground to the top.
      var r = t.radius_m + t.margin_m, ltext = "T" + (k + 1) + " safety ring R + D + S = " + r.toFixed(0) + " m";
      for (var h = 0; h < 4; h++) {
        var z = zMax + (zTop - zMax) * h / 3;
        for (var s2 = 0; s2 <= SIDES; s2++) {
          var a2 = 2 * Math.PI * s2 / SIDES;
          safety.x.push(t.center_x_m + r * Math.cos(a2)); safety.y.push(t.center_y_m + r * Math.sin(a2)); safety.z.push(z); safety.text.push(ltext);
        }
        safety.x.push(null); safety.y.push(null); safety.z.push(null); safety.text.push(null);
      }
    }
  });
  if (D.threats.length) {
    traces.push({
      type: "mesh3d", name: "threats (" + D.threats.length + " no-fly columns)", showlegend: true,
      x: mesh.x, y: mesh.y, z: mesh.z, i: mesh.i, j: mesh.j, k: mesh.k, text: mesh.text,
      color: K.threat, opacity: 0.35, flatshading: true, hovertemplate: "%{text}<extra></extra>"
    });
    traces.push({
      type: "scatter3d", mode: "lines", name: "threat tops", showlegend: false,
      x: rings.x, y: rings.y, z: rings.z, line: { color: K.threat, width: 4 }, hoverinfo: "skip"
    });
    traces.push({
      type: "scatter3d", mode: "text", name: "threat labels", showlegend: false,
      x: labels.x, y: labels.y, z: labels.z, text: labels.text,
      textfont: { color: K.ink, size: 13 }, textposition: "top center", hoverinfo: "skip"
    });
    if (safety.x.length) {
      traces.push({
        type: "scatter3d", mode: "lines", name: "safety ring R + D + S", showlegend: true,
        x: safety.x, y: safety.y, z: safety.z, text: safety.text,
        line: { color: K.safety_ring, width: 3, dash: "dash" }, hovertemplate: "%{text}<extra></extra>"
      });
    }
  }
  // Wind (spec §3, F5): one cone per region at its centre, pointing where the air moves, above
  // the highest ground; the hover gives the speed and the compass bearing it blows toward.
  if (D.wind && D.wind.vectors.length) {
    var WG = D.wind, cone = { x: [], y: [], z: [], u: [], v: [], w: [], text: [] };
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
    traces.push({
      type: "cone", name: "wind (" + WG.vectors.length + " regions)", showlegend: true, showscale: false,
      x: cone.x, y: cone.y, z: cone.z, u: cone.u, v: cone.v, w: cone.w, text: cone.text,
      // "scaled": sizes relative to the spacing of the region centres and the strongest wind.
      anchor: "center", sizemode: "scaled", sizeref: 0.2, opacity: 0.8,
      colorscale: [[0, K.wind], [1, K.wind]],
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
      type: "scatter3d", mode: "lines+markers", name: p.label + " (chosen)", x: c.x, y: c.y, z: c.z,
      line: { color: col(i), width: 7 },
      marker: {
        color: col(i), size: p.points.map(function (_, k) { return k === 0 || k === n - 1 ? 7 : 3; }),
        symbol: p.points.map(function (_, k) { return k === n - 1 ? "diamond" : "circle"; }),
        line: { color: K.ink, width: 1 }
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
    // Empty until a member is selected; the drone keeps its colour, drawn wider.
    highlightTrace[ps.uav_label] = traces.length;
    traces.push({
      type: "scatter3d", mode: "lines", name: ps.uav_label + " — selected", x: [], y: [], z: [],
      line: { color: col(u), width: 14 }, opacity: 0.55, showlegend: false,
      hovertemplate: ps.uav_label + " selected alternative<extra></extra>"
    });
  });
  var W = T.width_m, H = T.height_m;
  var layout3d = {
    // The legend goes in the bottom margin, under the scene, not on it.
    margin: { l: 0, r: 0, t: 10, b: 70 },
    legend: { orientation: "h", x: 0, y: -0.01, yanchor: "top", bgcolor: "rgba(255,255,255,0.9)", font: { size: 12 } },
    scene: {
      xaxis: { title: { text: "x east (m)" }, range: [0, W] },
      yaxis: { title: { text: "y north (m)" }, range: [0, H] },
      zaxis: { title: { text: "altitude (m)" }, range: [zBottom, zTop] },
      aspectmode: "manual", aspectratio: { x: W >= H ? 1 : W / H, y: W >= H ? H / W : 1, z: 0.45 },
      camera: { eye: { x: 0.95, y: -1.25, z: 0.75 } },
      domain: { x: [0, 1], y: [0, 1] }
    }
  };
  var sceneDiv = document.getElementById("scene3d");

  // Fronts: per UAV a 2-D scatter (axes chosen with two selectors, default pair from Rust) and
  // parallel coordinates (SVG).
  var names = D.objective_names;
  var fronts = [];
  var detail = document.getElementById("selection");
  var SVGNS = "http://www.w3.org/2000/svg";
  function fmt(v) { return Math.abs(v) >= 100 ? v.toFixed(1) : v.toPrecision(4); }
  function isFeasible(ps, k) { return ps.feasible.length === 0 || ps.feasible[k]; }
  function frontTraces(ps, u, ix, iy, sel) {
    var feas = [], infeas = [];
    ps.objectives.forEach(function (o, k) { (isFeasible(ps, k) ? feas : infeas).push(k); });
    var hover = "solution %{customdata}<br>" + names[ix] + ": %{x:.4g}<br>" + names[iy] + ": %{y:.4g}";
    function tr(idx, name, marker, what) {
      return {
        type: "scatter", mode: "markers", name: name, customdata: idx,
        x: idx.map(function (k) { return ps.objectives[k][ix]; }), y: idx.map(function (k) { return ps.objectives[k][iy]; }),
        marker: marker, hovertemplate: hover + "<extra>" + what + "</extra>"
      };
    }
    return [
      tr(feas, "feasible", { color: col(u), size: 9, opacity: 0.85, line: { color: K.ink, width: 0.5 } }, "feasible"),
      tr(infeas, "infeasible", { color: K.infeasible, size: 8, symbol: "x" }, "infeasible"),
      tr([ps.chosen], "chosen", { color: col(u), size: 16, symbol: "diamond", line: { color: K.ink, width: 2 } }, "chosen"),
      // Open symbols are stroked in marker.color.
      tr([sel], "selected", { color: K.ink, size: 22, symbol: "circle-open", line: { width: 2.5 } }, "selected")
    ];
  }
  function frontLayout(ix, iy) {
    return {
      margin: { l: 64, r: 8, t: 8, b: 48 }, legend: { orientation: "h", x: 0, y: 1.02, yanchor: "bottom" },
      xaxis: { title: { text: names[ix] }, zeroline: false, automargin: true },
      yaxis: { title: { text: names[iy] }, zeroline: false, automargin: true },
      hovermode: "closest"
    };
  }

  // Parallel coordinates: one vertical axis per objective (min at the bottom: lower is better),
  // one polyline per member; feasible in the drone's colour, infeasible grey and dashed.
  function parcoords(ps, u, box) {
    var m = names.length, wv = 760, hv = 300, top = 46, bottom = 34, left = 64, right = 72;
    var svg = document.createElementNS(SVGNS, "svg");
    svg.setAttribute("viewBox", "0 0 " + wv + " " + hv);
    svg.setAttribute("class", "parcoords");
    svg.setAttribute("role", "img");
    svg.setAttribute("aria-label", ps.uav_label + " Pareto front, parallel coordinates");
    var lo = [], hi = [];
    for (var i = 0; i < m; i++) {
      lo.push(Infinity); hi.push(-Infinity);
      ps.objectives.forEach(function (o) { lo[i] = Math.min(lo[i], o[i]); hi[i] = Math.max(hi[i], o[i]); });
    }
    function ax(i) { return m === 1 ? wv / 2 : left + i * (wv - left - right) / (m - 1); }
    function ay(i, v) { var d = hi[i] - lo[i]; return hv - bottom - (d > 0 ? (v - lo[i]) / d : 0.5) * (hv - top - bottom); }
    function el(tag, attrs, text) {
      var e = document.createElementNS(SVGNS, tag);
      Object.keys(attrs).forEach(function (a) { e.setAttribute(a, attrs[a]); });
      if (text !== undefined) { e.textContent = text; }
      svg.appendChild(e); return e;
    }
    var lines = [];
    // Infeasible first, then feasible, chosen last (drawn on top).
    var order = ps.objectives.map(function (_, k) { return k; });
    order.sort(function (a, b) {
      var ra = a === ps.chosen ? 2 : isFeasible(ps, a) ? 1 : 0, rb = b === ps.chosen ? 2 : isFeasible(ps, b) ? 1 : 0;
      return ra - rb || a - b;
    });
    order.forEach(function (k) {
      var pts = ps.objectives[k].map(function (v, i) { return ax(i).toFixed(1) + "," + ay(i, v).toFixed(1); }).join(" ");
      var f = isFeasible(ps, k), chosen = k === ps.chosen;
      var line = el("polyline", {
        points: pts, fill: "none", "data-k": k,
        "class": "pc-line" + (f ? " feasible" : " infeasible") + (chosen ? " chosen" : ""),
        stroke: f ? col(u) : K.infeasible, "stroke-width": chosen ? 4 : 2,
        "stroke-dasharray": f ? "none" : "5 4", "stroke-opacity": f ? 0.85 : 0.7
      });
      var tip = document.createElementNS(SVGNS, "title");
      tip.textContent = ps.uav_label + " solution " + k + (chosen ? " (chosen)" : "") + (f ? "" : " — infeasible") + "\n" +
        names.map(function (n, i) { return n + ": " + fmt(ps.objectives[k][i]); }).join("\n");
      line.appendChild(tip);
      lines[k] = line;
    });
    for (var a = 0; a < m; a++) {
      var x = ax(a);
      el("line", { x1: x, x2: x, y1: top, y2: hv - bottom, stroke: "#444", "stroke-width": 1 });
      // The name and unit, on two lines when it has a unit in brackets.
      var nm = names[a], br = nm.indexOf(" (");
      var t = el("text", { x: x, y: 14, "text-anchor": "middle", "class": "pc-name" });
      var s1 = document.createElementNS(SVGNS, "tspan"); s1.setAttribute("x", x); s1.textContent = br > 0 ? nm.slice(0, br) : nm; t.appendChild(s1);
      if (br > 0) { var s2 = document.createElementNS(SVGNS, "tspan"); s2.setAttribute("x", x); s2.setAttribute("dy", "14"); s2.textContent = nm.slice(br + 1); t.appendChild(s2); }
      el("text", { x: x, y: top - 4, "text-anchor": "middle", "class": "pc-tick" }, fmt(hi[a]));
      el("text", { x: x, y: hv - bottom + 14, "text-anchor": "middle", "class": "pc-tick" }, fmt(lo[a]));
    }
    el("text", { x: 4, y: hv - 4, "class": "pc-tick" }, "each axis: min (best) at the bottom, max at the top · dashed grey: infeasible · thick: chosen");
    svg.addEventListener("click", function (ev) {
      var k = ev.target && ev.target.getAttribute && ev.target.getAttribute("data-k");
      if (k !== null && k !== undefined) { select(u, +k).catch(fail); }
    });
    box.appendChild(svg);
    return { svg: svg, lines: lines };
  }

  // Mission files generated in the page (QGroundControl plan v1 and QGC WPL 110), the same
  // layout as firepath's own `.plan` / `.waypoints` writers (crates/mission).
  function planText(ps, k) {
    var mi = ps.members[k], speed = ps.speed_mps;
    var items = mi.waypoints_wgs84.map(function (w, i) {
      return {
        AMSLAltAboveTerrain: null, Altitude: w[2], AltitudeMode: 2, autoContinue: true,
        command: i === 0 ? 22 : 16, doJumpId: i + 1, frame: 0,
        params: [0, 0, 0, null, w[0], w[1], w[2]], type: "SimpleItem"
      };
    });
    // the mission's final item (return to launch, land, loiter), as the .plan files write it
    var end = mi.mission_end;
    if (end) {
      var p = end.position_wgs84, seq = items.length + 1;
      items.push(p ? {
        AMSLAltAboveTerrain: null, Altitude: p[2], AltitudeMode: 2, autoContinue: true,
        command: end.command, doJumpId: seq, frame: end.plan_frame,
        params: [0, 0, 0, null, p[0], p[1], p[2]], type: "SimpleItem"
      } : {
        autoContinue: true, command: end.command, doJumpId: seq, frame: end.plan_frame,
        params: [0, 0, 0, 0, 0, 0, 0], type: "SimpleItem"
      });
    }
    var plan = {
      fileType: "Plan",
      geoFence: {
        circles: D.geofence_wgs84.map(function (c) { return { circle: { center: [c[0], c[1]], radius: c[2] }, inclusion: false, version: 1 }; }),
        polygons: [], version: 2
      },
      groundStation: "QGroundControl",
      mission: {
        cruiseSpeed: speed, firmwareType: 0, globalPlanAltitudeMode: 2, hoverSpeed: speed, items: items,
        plannedHomePosition: mi.home_wgs84, vehicleType: 2, version: 2
      },
      rallyPoints: { points: [], version: 2 },
      version: 1
    };
    return JSON.stringify(plan, null, 4) + "\n";
  }
  function wplText(ps, k) {
    var mi = ps.members[k];
    function row(i, cur, cmd, w, frame) {
      return [i, cur, frame || 0, cmd, "0.00000000", "0.00000000", "0.00000000", "0.00000000",
        w[0].toFixed(8), w[1].toFixed(8), w[2].toFixed(6), 1].join("\t") + "\r\n";
    }
    var out = "QGC WPL 110\r\n" + row(0, 1, 16, mi.home_wgs84);
    mi.waypoints_wgs84.forEach(function (w, i) { out += row(i + 1, 0, i === 0 ? 22 : 16, w); });
    var end = mi.mission_end;
    if (end) {
      out += row(mi.waypoints_wgs84.length + 1, 0, end.command, end.position_wgs84 || [0, 0, 0], end.wpl_frame);
    }
    return out;
  }
  // Google Earth: the member's path as a KML line at absolute altitudes (lon,lat,alt).
  function kmlText(ps, k) {
    var mi = ps.members[k];
    var esc = function (t) { return String(t).replace(/&/g, "&amp;").replace(/</g, "&lt;").replace(/>/g, "&gt;"); };
    var coords = mi.waypoints_wgs84.map(function (w) { return w[1].toFixed(8) + "," + w[0].toFixed(8) + "," + w[2].toFixed(2); }).join(" ");
    var name = esc(ps.uav_label + " solution " + k);
    return '<?xml version="1.0" encoding="UTF-8"?>\n<kml xmlns="http://www.opengis.net/kml/2.2">\n<Document><name>' + name +
      "</name>\n<Placemark><name>" + name + "</name><LineString><altitudeMode>absolute</altitudeMode><coordinates>" + coords +
      "</coordinates></LineString></Placemark>\n</Document>\n</kml>\n";
  }
  function download(name, text, type) {
    var url = URL.createObjectURL(new Blob([text], { type: type }));
    var a = document.createElement("a");
    a.href = url; a.download = name; document.body.appendChild(a); a.click();
    setTimeout(function () { URL.revokeObjectURL(url); a.remove(); }, 1000);
  }

  function showDetail(u, k) {
    var ps = D.path_sets[u], mi = ps.members[k], feasible = isFeasible(ps, k);
    detail.innerHTML = "";
    detail.style.borderLeftColor = col(u);
    var head = document.createElement("div"); head.className = "detail-head";
    head.textContent = ps.uav_label + ", solution " + k + (k === ps.chosen ? " (chosen)" : "") + " — " + (feasible ? "feasible" : "infeasible");
    detail.appendChild(head);
    var dl = document.createElement("dl");
    function item(name, value) {
      var dt = document.createElement("dt"); dt.textContent = name; dl.appendChild(dt);
      var dd = document.createElement("dd"); dd.textContent = value; dl.appendChild(dd);
    }
    if (mi) {
      item("length", mi.length_m.toFixed(0) + " m");
      item("min clearance", mi.min_clearance_m.toFixed(1) + " m AGL");
      item("min separation", mi.min_separation_m === null || mi.min_separation_m === undefined ? "— (no earlier drone)" : mi.min_separation_m.toFixed(1) + " m");
    }
    names.forEach(function (n, i) { item(n, fmt(ps.objectives[k][i])); });
    detail.appendChild(dl);
    if (mi && mi.constraints.length) {
      var ul = document.createElement("ul"); ul.className = "constraints";
      mi.constraints.forEach(function (c) {
        var li = document.createElement("li");
        var state = c.amount > 0 ? "violated" : c.binding ? "binds" : "ok";
        li.className = "c-" + state;
        li.textContent = c.name + ": " + state + (c.note ? " — " + c.note : "");
        ul.appendChild(li);
      });
      detail.appendChild(ul);
    }
    var bar = document.createElement("div"); bar.className = "downloads";
    var geo = mi && mi.home_wgs84 && mi.waypoints_wgs84.length > 0;
    var why = !mi ? "no member details" : !geo ? "the terrain has no WGS84 georeference: no mission file" : !feasible ? "infeasible: not offered as a mission" : "";
    var base = ps.uav_label.replace(/[^A-Za-z0-9_-]+/g, "_") + "-solution-" + k;
    [["download-plan", "Download .plan (QGroundControl)", base + ".plan", function () { return planText(ps, k); }, "application/json"],
     ["download-waypoints", "Download .waypoints (Mission Planner)", base + ".waypoints", function () { return wplText(ps, k); }, "text/plain"],
     ["download-kml", "Download .kml (Google Earth)", base + ".kml", function () { return kmlText(ps, k); }, "application/vnd.google-earth.kml+xml"]]
      .forEach(function (b) {
        var btn = document.createElement("button");
        btn.type = "button"; btn.id = b[0]; btn.textContent = b[1];
        if (why) { btn.disabled = true; btn.title = why; } else { btn.addEventListener("click", function () { download(b[2], b[3](), b[4]); }); }
        bar.appendChild(btn);
      });
    if (why) { var note = document.createElement("span"); note.className = "why"; note.textContent = why; bar.appendChild(note); }
    detail.appendChild(bar);
  }

  function select(u, k) {
    var f = fronts[u], ps = D.path_sets[u];
    if (!f || !(k >= 0 && k < ps.paths.length)) { return Promise.reject(new Error("no solution " + k + " for UAV " + u)); }
    f.selected = k;
    var c = pathXYZ(ps.paths[k]);
    showDetail(u, k);
    f.pc.lines.forEach(function (l, j) { if (l) { l.classList.toggle("selected", j === k); } });
    var line = f.pc.lines[k]; if (line) { line.parentNode.appendChild(line); }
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
      var box = document.createElement("div"); box.className = "front"; box.style.borderTopColor = col(u);
      var h = document.createElement("div"); h.className = "controls";
      var title = document.createElement("b"); title.textContent = ps.uav_label + " "; h.appendChild(title);
      var pair = D.default_pairs[u] || [0, Math.min(1, names.length - 1)];
      function picker(label, init) {
        var lab = document.createElement("label");
        var s = document.createElement("select");
        names.forEach(function (n, i) { var o = document.createElement("option"); o.value = i; o.textContent = n; if (i === init) { o.selected = true; } s.appendChild(o); });
        lab.appendChild(document.createTextNode(label)); lab.appendChild(s); h.appendChild(lab); return s;
      }
      var sx = picker("x ", pair[0]), sy = picker("y ", pair[1]);
      var div = document.createElement("div"); div.className = "fplot"; div.id = "front-" + u;
      var pcBox = document.createElement("div"); pcBox.className = "pc"; pcBox.id = "parcoords-" + u;
      box.appendChild(h); box.appendChild(div); box.appendChild(pcBox); list.appendChild(box);
      var f = { div: div, ix: pair[0], iy: pair[1], selected: ps.chosen };
      f.pc = parcoords(ps, u, pcBox);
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
    if (D.path_sets.length) { showDetail(0, D.path_sets[0].chosen); }
    window.firepath = {
      timings: timings, data: D, select: select, fronts: fronts, highlightTrace: highlightTrace,
      pathTrace: pathTrace, setTrace: setTrace, view: { zTop: zTop, pathTop: pathTop },
      planText: planText, wplText: wplText, kmlText: kmlText
    };
    document.body.setAttribute("data-ready", "1");
  }).catch(fail);
})();

// The views of report.html over XsDecode (decoders.js). State lives in `view`; render() draws the whole frame
// into an ImageData at 1:1 and the canvas scales it by the zoom with smoothing off. Test hook: a location hash
// "#selftest=<base64 JSON>" (written by tests/report/) runs assertions in the page and sets document.title to
// "xs-selftest PASS ..." or "xs-selftest FAIL ..." with details in #xs-selftest-log.
"use strict";
(() => {
  const $ = (id) => document.getElementById(id);
  const fr = Math.fround;
  const consoleErrors = [];
  window.addEventListener("error", (e) => consoleErrors.push(String(e.message)));
  window.addEventListener("unhandledrejection", (e) => consoleErrors.push("unhandled rejection: " + e.reason));
  const originalError = console.error.bind(console);
  console.error = (...args) => { consoleErrors.push(args.join(" ")); originalError(...args); };

  const meta = JSON.parse($("xs-meta").textContent);
  const summary = meta.summary, raw = meta.raw;
  const W = raw.width, H = raw.height, N = W * H;
  const inverseExposure = XsDecode.fromBits(parseInt(raw.inverse_exposure_bits, 16));
  // One line per scheme kind: what it is and what to look for (docs/evidence/halo3.md §1.2-1.4).
  const captions = {
    fp32: "Host binary32 RGB in two k_32_32_FLOAT targets: the reference every error is measured against.",
    "16f": "k_16_16_16_16_FLOAT, Xenos fp16 (no Inf/NaN, max 131008): precise everywhere, but 8 bytes per pixel and no blending on the hardware — lights and transparents are emulated.",
    "7e3": "k_2_10_10_10_FLOAT: 7-bit mantissa, 3-bit exponent, [0, 31.875]. Push the exposure up: the darks hold levels, but highlights clip at 32× white.",
    "10bit": "k_2_10_10_10 unorm: 1024 linear levels in [0, 1]. Everything above white clips; push the exposure up to see bands in the darks.",
    "8bit": "k_8_8_8_8 unorm: 256 linear levels in [0, 1]. The dark bands are the talk's point: raise the exposure by 5–8 stops.",
    "16bit": "k_16_16_16_16 fixed point [−32, 32]: fine steps of 1/1024, headroom to 32× white.",
    dual: "Halo 3's two targets: RT0 = min(c, 1) and RT1 = c / M, reconstructed as max(RT0, RT1·M). Below white RT1's rounding can win; look for steps near and above white.",
  };

  // --- data ---------------------------------------------------------------------------------------------------
  async function inflate(element) {
    const text = element.textContent;
    const response = await fetch("data:application/octet-stream;base64," + text);
    const stream = response.body.pipeThrough(new DecompressionStream("deflate"));
    return new Uint8Array(await new Response(stream).arrayBuffer());
  }
  function unshuffle(bytes, words) {  // report.h: byte k of every word stored together
    const out = new Uint32Array(words);
    for (let i = 0; i < words; ++i)
      out[i] = (bytes[i] | (bytes[words + i] << 8) | (bytes[2 * words + i] << 16) | (bytes[3 * words + i] << 24)) >>> 0;
    return out;
  }
  const schemes = raw.schemes.map((s) => ({ ...s, words: [], exposed: null, metrics: null }));
  const byName = new Map(schemes.map((s) => [s.name, s]));
  for (const s of summary.schemes) if (byName.has(s.name)) byName.get(s.name).metrics = s;

  // Decoded and reconstructed exposed RGB of every pixel (binary32), as frame/frame.cpp's resolve.
  function reconstructAll(s) {
    const out = new Float32Array(N * 3);
    const d0 = [0, 0, 0, 0], d1 = [0, 0, 0, 0], rgb = [0, 0, 0];
    const t0 = s.targets[0], t1 = s.targets[1];
    for (let p = 0; p < N; ++p) {
      XsDecode.resolveForFrame(t0, XsDecode.decodeAveraged(t0, s.words[0], p, d0));
      if (t1) XsDecode.resolveForFrame(t1, XsDecode.decodeAveraged(t1, s.words[1], p, d1));
      XsDecode.reconstruct(s, d0, d1, rgb);
      out[3 * p] = rgb[0]; out[3 * p + 1] = rgb[1]; out[3 * p + 2] = rgb[2];
    }
    return out;
  }

  // --- pixel values ---------------------------------------------------------------------------------------------
  const luminance = (r, g, b) => 0.2126 * r + 0.7152 * g + 0.0722 * b;  // Rec. 709, as compare/metrics.h
  // The value the display transform receives: 2^stops x the reconstructed exposed value (the frame's exposure
  // is already in it, so stops = 0 is the frame as rendered, before bloom). Exact for whole and quarter stops
  // away from overflow: a power-of-two factor only changes the exponent when stops is whole.
  function linearInput(s, p, c, stops) { return fr(s.exposed[3 * p + c] * fr(2 ** stops)); }
  // compare/metrics.h: max_c |t_c - r_c| / max(max_c r_c, floor / E), here on exposed values (E = 1).
  const kExposedFloor = summary.metrics ? summary.metrics.floor_exposed : 1 / 4096;
  function relativeError(s, p) {
    const t = s.exposed, r = schemes[0].exposed;
    let num = 0, den = 0;
    for (let c = 0; c < 3; ++c) { num = Math.max(num, Math.abs(t[3 * p + c] - r[3 * p + c])); den = Math.max(den, r[3 * p + c]); }
    return num / Math.max(den, kExposedFloor);
  }
  function readout(s, x, y) {
    const p = y * W + x;
    const targets = s.targets.map((t, i) => {
      const words = s.words[i], codes = [], decoded = [];
      for (let k = 0; k < t.samples; ++k) {
        const at = (p * t.samples + k) * t.words_per_sample;
        const lo = words[at], hi = t.words_per_sample > 1 ? words[at + 1] : 0;
        codes.push(t.words_per_sample > 1 ? hex(hi) + "_" + hex(lo) : hex(lo));
      }
      XsDecode.decodeAveraged(t, words, p, decoded);
      return { format: t.format, codes, decoded };
    });
    const exposed = [0, 1, 2].map((c) => s.exposed[3 * p + c]);
    const radiance = exposed.map((v) => fr(v * inverseExposure));
    const reference = [0, 1, 2].map((c) => fr(schemes[0].exposed[3 * p + c] * inverseExposure));
    const yt = luminance(...radiance), yr = luminance(...reference);
    const errorStops = yt > 0 && yr > 0 ? Math.log2(yt / yr) : yt === yr ? 0 : yt > yr ? Infinity : -Infinity;
    return { x, y, scheme: s.name, targets, exposed, radiance, reference, errorStops };
  }
  const hex = (v) => (v >>> 0).toString(16).padStart(8, "0");
  const num = (v) => (Math.abs(v) >= 1e4 || (Math.abs(v) < 1e-3 && v !== 0) ? v.toExponential(5) : v.toPrecision(6));
  const triple = (a) => a.slice(0, 3).map(num).join(", ");
  function readoutText(r) {
    let text = `${r.scheme}  x ${r.x}  y ${r.y}\n`;
    r.targets.forEach((t, i) => {
      text += `rt${i} ${t.format}\n  code ${t.codes.join(" ")}\n  decoded ${t.decoded.map(num).join(", ")}\n`;
    });
    text += `exposed     ${triple(r.exposed)}\nradiance    ${triple(r.radiance)}\nfp32 ref    ${triple(r.reference)}\n`;
    text += `error       ${Number.isFinite(r.errorStops) ? (r.errorStops >= 0 ? "+" : "") + r.errorStops.toFixed(4) : r.errorStops} stops (luminance)`;
    return text;
  }

  // --- colour maps ------------------------------------------------------------------------------------------------
  // Piecewise-linear through anchor colours (our own choice of anchors; a perceptual dark-to-bright ramp for the
  // error, a blue-green-yellow-red ramp for luminance).
  function ramp(anchors) {
    return (t) => {
      t = Math.min(1, Math.max(0, t)) * (anchors.length - 1);
      const i = Math.min(anchors.length - 2, Math.floor(t)), f = t - i, a = anchors[i], b = anchors[i + 1];
      return [a[0] + (b[0] - a[0]) * f, a[1] + (b[1] - a[1]) * f, a[2] + (b[2] - a[2]) * f];
    };
  }
  const errorRamp = ramp([[0, 0, 4], [40, 11, 84], [101, 21, 110], [159, 42, 99], [212, 72, 66], [245, 125, 21], [250, 193, 39], [252, 255, 164]]);
  const lumRamp = ramp([[48, 18, 59], [70, 107, 227], [40, 187, 236], [50, 242, 152], [164, 252, 60], [237, 208, 58], [251, 128, 34], [210, 49, 5], [122, 4, 3]]);
  const kErrorDecades = [-6, 0];   // error view: 1e-6 .. 1
  const kFalseStops = [-12, 4];    // false colour: log2 of exposed luminance relative to white

  // --- state and rendering ------------------------------------------------------------------------------------------
  const firstOf = (kinds) => {  // the first scheme of the first kind present
    for (const kind of kinds) { const i = schemes.findIndex((s) => s.kind === kind); if (i >= 0) return i; }
    return 0;
  };
  const view = { a: firstOf(["8bit", "7e3", "dual", "10bit", "16bit", "16f"]), b: 0, mode: "wipe", wipe: 0.5, stops: 0, display: "halo", zebra: false, zoom: 1, flipped: false };
  // The largest whole zoom at which the frame fits the viewer's width (1 for frames wider than it).
  const fitZoom = () => {
    const fit = Math.floor(($("xs-scroll").clientWidth - 2) / W);
    return [...$("xs-zoom").options].map((o) => +o.value).filter((z) => z <= fit).reduce((a, z) => Math.max(a, z), 1);
  };
  const canvas = $("xs-canvas");
  const ctx = canvas.getContext("2d");
  const frame = new ImageData(W, H);
  const backing = document.createElement("canvas");
  backing.width = W; backing.height = H;
  const backingCtx = backing.getContext("2d");

  // Display colour of one pixel of one scheme into `out` (0..255 each); returns 1 clipped, -1 crushed, 0 else.
  const tmp = [0, 0, 0];
  function shade(s, p, out) {
    if (view.display === "error") {
      const e = relativeError(s, p);
      const t = e > 0 ? (Math.log10(e) - kErrorDecades[0]) / (kErrorDecades[1] - kErrorDecades[0]) : 0;
      const c = errorRamp(t);
      out[0] = c[0]; out[1] = c[1]; out[2] = c[2];
      return 0;
    }
    const r = linearInput(s, p, 0, view.stops), g = linearInput(s, p, 1, view.stops), b = linearInput(s, p, 2, view.stops);
    if (view.display === "falsecolor") {
      const y = luminance(r, g, b);
      const t = y > 0 ? (Math.log2(y) - kFalseStops[0]) / (kFalseStops[1] - kFalseStops[0]) : 0;
      const c = y > 0 ? lumRamp(t) : [0, 0, 0];
      out[0] = c[0]; out[1] = c[1]; out[2] = c[2];
    } else if (view.display === "srgb") {
      out[0] = XsDecode.srgbCode(r); out[1] = XsDecode.srgbCode(g); out[2] = XsDecode.srgbCode(b);
    } else {
      XsDecode.haloDisplay(r, g, b, tmp);
      out[0] = tmp[0]; out[1] = tmp[1]; out[2] = tmp[2];
    }
    const hi = Math.max(out[0], out[1], out[2]);
    return hi >= 255 ? 1 : hi <= 0 && (r > 0 || g > 0 || b > 0 || schemes[0].exposed[3 * p + 1] > 0) ? -1 : 0;
  }
  function shownSchemes() {
    const a = schemes[view.a], b = schemes[view.b];
    if (view.mode === "flip") return view.flipped ? [b, b] : [a, a];
    if (view.mode === "single") return [a, a];
    return [a, b];
  }
  function render() {
    const [left, right] = shownSchemes();
    const split = Math.round(view.wipe * W);
    const data = frame.data, out = [0, 0, 0];
    for (let y = 0; y < H; ++y) {
      for (let x = 0; x < W; ++x) {
        const p = y * W + x, s = x < split ? left : right;
        const clip = shade(s, p, out);
        let r = out[0], g = out[1], b = out[2];
        if (view.zebra && clip !== 0 && ((x + y) >> 2) % 2 === 0) {
          if (clip > 0) { r = 255; g = 40; b = 160; } else { r = 40; g = 120; b = 255; }
        }
        data[4 * p] = r; data[4 * p + 1] = g; data[4 * p + 2] = b; data[4 * p + 3] = 255;
      }
    }
    backingCtx.putImageData(frame, 0, 0);
    canvas.width = W * view.zoom; canvas.height = H * view.zoom;
    ctx.imageSmoothingEnabled = false;
    ctx.drawImage(backing, 0, 0, W * view.zoom, H * view.zoom);
    if (left !== right) {
      ctx.fillStyle = "#f0b429";
      ctx.fillRect(split * view.zoom - 1, 0, 2, H * view.zoom);
      ctx.font = "13px system-ui, sans-serif";
      const label = (text, x) => { ctx.fillStyle = "rgba(0,0,0,0.6)"; ctx.fillRect(x - 4, 6, ctx.measureText(text).width + 8, 20); ctx.fillStyle = "#fff"; ctx.fillText(text, x, 21); };
      label(left.name, 10);
      label(right.name, split * view.zoom + 10);
    }
    drawLegend();
    showCaptions();
    $("xs-stops-out").textContent = (view.stops >= 0 ? "+" : "−") + Math.abs(view.stops).toFixed(2);
  }
  function drawLegend() {
    const l = $("xs-legend"), c = l.getContext("2d");
    c.clearRect(0, 0, l.width, l.height);
    c.fillStyle = "#9aa0ad"; c.font = "11px system-ui, sans-serif";
    let map = null, ticks = [], title = "";
    if (view.display === "error") {
      map = errorRamp; title = "relative error vs fp32 (log₁₀)";
      for (let d = kErrorDecades[0]; d <= kErrorDecades[1]; ++d) ticks.push([(d - kErrorDecades[0]) / (kErrorDecades[1] - kErrorDecades[0]), "1e" + d]);
    } else if (view.display === "falsecolor") {
      map = lumRamp; title = "log₂ exposed luminance (0 = white)";
      for (let k = kFalseStops[0]; k <= kFalseStops[1]; k += 4) ticks.push([(k - kFalseStops[0]) / (kFalseStops[1] - kFalseStops[0]), String(k)]);
    } else {
      c.fillText(view.display === "halo" ? "Halo 3 tone curve (W = 1.4938) + PWL gamma;" : "sRGB of the clipped linear value", 4, 14);
      c.fillText(view.display === "halo" ? "bloom is not applied here" : "(display white = 1)", 4, 28);
      if (view.zebra) c.fillText("zebra: magenta = clipped, blue = crushed", 4, 42);
      return;
    }
    c.fillText(title, 4, 11);
    for (let i = 0; i < 292; ++i) { const col = map(i / 291); c.fillStyle = `rgb(${col[0]},${col[1]},${col[2]})`; c.fillRect(4 + i, 15, 1, 14); }
    c.fillStyle = "#9aa0ad";
    for (const [t, text] of ticks) c.fillText(text, Math.min(4 + t * 291, 280) - (t > 0 ? 8 : 0), 42);
  }
  function showCaptions() {
    const [left, right] = shownSchemes();
    const list = left === right ? [left] : [left, right];
    $("xs-captions").innerHTML = "";
    for (const s of list) {
      const d = document.createElement("div");
      d.className = "xs-caption";
      const b = document.createElement("b");
      b.textContent = s.name + ": ";
      d.append(b, captions[s.kind] || "");
      $("xs-captions").append(d);
    }
    for (const row of document.querySelectorAll("#xs-table tr[data-scheme]"))
      row.classList.toggle("xs-current", list.some((s) => s.name === row.dataset.scheme));
  }

  // --- table and plots ------------------------------------------------------------------------------------------
  function buildTable() {
    const columns = [
      ["scheme", (m) => m.name], ["mean rel err", (m) => m.mean_relative_error.toExponential(3)],
      ["max rel err", (m) => m.max_relative_error.toExponential(3)],
      // Distinct RGB triples in the darkest / brightest luminance bands (compare/metrics.h; texture and noise
      // dominate them — the per-stop banding on smooth pixels is compare/banding.h, in summary.json).
      ["RGB dark", (m) => `${m.distinct_rgb_dark.levels}/${m.distinct_rgb_dark.reference_levels}`],
      ["RGB bright", (m) => `${m.distinct_rgb_bright.levels}/${m.distinct_rgb_bright.reference_levels}`],
      ["clipped %", (m) => (100 * m.clipped_fraction).toFixed(2)], ["blending", (m) => m.blending],
      ["bytes/px", (m) => m.bytes_per_pixel], ["EDRAM tiles", (m) => m.edram_tiles], ["ms", (m) => (1000 * m.render_seconds).toFixed(1)],
      // The stops wedge only (compare stops): the usable exposure range measured from the rendered wedge
      // beside the model's (compare/stops_wedge_measure.h).
      ["usable stops measured / model", (m) => {
        if (m.usable_stops_measured === undefined) throw new Error("not the stops scene");
        return `${m.usable_stops_measured.toFixed(2)} / ${m.usable_stops_model.toFixed(2)}`;
      }],
    ];
    const table = document.createElement("table");
    const head = table.insertRow();
    for (const [name] of columns) { const th = document.createElement("th"); th.textContent = name; head.append(th); }
    for (const m of summary.schemes) {
      const row = table.insertRow();
      row.dataset.scheme = m.name;
      for (const [, get] of columns) { let v = "–"; try { v = String(get(m)); } catch (e) { /* field absent */ } row.insertCell().textContent = v; }
    }
    $("xs-table").append(table);
  }
  const palette = ["#e4e6eb", "#f0b429", "#4ec9b0", "#c586c0", "#569cd6", "#ce9178", "#9cdcfe", "#f44747", "#b5cea8", "#d7ba7d"];
  const colourOf = (name) => palette[Math.max(0, schemes.findIndex((s) => s.name === name)) % palette.length];
  function plot(canvasId, series, yLabel, logY) {
    const c = $(canvasId), g = c.getContext("2d"), w = c.width, h = c.height, L = 56, R = 110, T = 12, B = 36;
    g.clearRect(0, 0, w, h);
    const xs = series.flatMap((s) => s.points.map((p) => p[0])), ys = series.flatMap((s) => s.points.map((p) => p[1])).filter((v) => (logY ? v > 0 : true));
    if (!xs.length || !ys.length) return;
    const x0 = Math.min(...xs), x1 = Math.max(...xs) + 1e-9;
    const ty = (v) => (logY ? Math.log10(v) : v);
    let y0 = Math.floor(Math.min(...ys.map(ty))), y1 = Math.ceil(Math.max(...ys.map(ty)));
    if (y1 <= y0) y1 = y0 + 1;
    const px = (x) => L + ((x - x0) / (x1 - x0)) * (w - L - R), py = (v) => h - B - ((ty(v) - y0) / (y1 - y0)) * (h - T - B);
    g.strokeStyle = "#343844"; g.fillStyle = "#9aa0ad"; g.font = "11px system-ui, sans-serif";
    for (let k = y0; k <= y1; ++k) { const y = h - B - ((k - y0) / (y1 - y0)) * (h - T - B); g.beginPath(); g.moveTo(L, y); g.lineTo(w - R, y); g.stroke(); g.fillText(logY ? "1e" + k : String(k), 6, y + 4); }
    for (let x = Math.ceil(x0); x <= x1; x += 2) { g.fillText(String(x), px(x) - 6, h - B + 14); }
    g.fillText("exposure stop k (reference exposed luminance in [2^k, 2^(k+1)))", L, h - 6);
    series.forEach((s, i) => {
      g.strokeStyle = colourOf(s.name); g.lineWidth = 1.6; g.beginPath();
      let started = false;
      for (const [x, y] of s.points) { if (logY && !(y > 0)) { started = false; continue; } if (!started) { g.moveTo(px(x), py(y)); started = true; } else g.lineTo(px(x), py(y)); }
      g.stroke();
      g.fillStyle = colourOf(s.name); g.fillText(s.name, w - R + 8, T + 12 + 15 * i);
    });
    g.lineWidth = 1;
    g.fillStyle = "#9aa0ad"; g.fillText(yLabel, L + 4, T + 10);
  }
  function errorPlot() {
    const series = summary.schemes.filter((m) => m.name !== "fp32" && m.stops).map((m) => ({ name: m.name, points: m.stops.filter((b) => b.pixels > 0).map((b) => [b.stop, b.mean_relative_error]) }));
    plot("xs-plot-error", series, "mean relative error (log)", true);
  }
  // Levels per stop, measured here: distinct reconstructed luminances (binary64 of the binary32 RGB) among the
  // pixels whose fp32 reference exposed luminance lies in [2^k, 2^(k+1)).
  function levelsPlot() {
    const ref = schemes[0].exposed, bins = new Int16Array(N);
    for (let p = 0; p < N; ++p) { const y = luminance(ref[3 * p], ref[3 * p + 1], ref[3 * p + 2]); bins[p] = y > 0 ? Math.max(-30, Math.min(10, Math.floor(Math.log2(y)))) : -99; }
    const series = schemes.map((s) => {
      const sets = new Map();
      for (let p = 0; p < N; ++p) {
        if (bins[p] === -99) continue;
        let set = sets.get(bins[p]);
        if (!set) sets.set(bins[p], (set = new Set()));
        set.add(luminance(s.exposed[3 * p], s.exposed[3 * p + 1], s.exposed[3 * p + 2]));
      }
      return { name: s.name, points: [...sets.entries()].sort((a, b) => a[0] - b[0]).map(([k, set]) => [k, set.size]) };
    });
    plot("xs-plot-levels", series, "distinct levels (log)", true);
  }

  // --- interaction ------------------------------------------------------------------------------------------------
  function pixelAt(event) {
    const rect = canvas.getBoundingClientRect();
    const x = Math.floor((event.clientX - rect.left) / view.zoom), y = Math.floor((event.clientY - rect.top) / view.zoom);
    return x >= 0 && y >= 0 && x < W && y < H ? [x, y] : null;
  }
  function schemeUnder(x) {
    const [left, right] = shownSchemes();
    return x < Math.round(view.wipe * W) ? left : right;
  }
  function setStops(stops) {
    view.stops = Math.max(-20, Math.min(20, Math.round(stops * 4) / 4));
    $("xs-stops").value = String(view.stops);
    render();
  }
  function wire() {
    for (const id of ["xs-a", "xs-b"]) {
      const select = $(id);
      schemes.forEach((s, i) => select.add(new Option(s.name, String(i))));
    }
    $("xs-a").value = String(view.a); $("xs-b").value = String(view.b);
    $("xs-a").onchange = (e) => { view.a = +e.target.value; render(); };
    $("xs-b").onchange = (e) => { view.b = +e.target.value; render(); };
    $("xs-mode").onchange = (e) => { view.mode = e.target.value; render(); };
    $("xs-wipe").oninput = (e) => { view.wipe = +e.target.value; render(); };
    $("xs-stops").oninput = (e) => setStops(+e.target.value);
    $("xs-display").onchange = (e) => { view.display = e.target.value; render(); };
    $("xs-zebra").onchange = (e) => { view.zebra = e.target.checked; render(); };
    $("xs-zoom").onchange = (e) => { view.zoom = +e.target.value; render(); };
    canvas.addEventListener("mousemove", (e) => {
      const at = pixelAt(e);
      if (at) $("xs-readout").textContent = readoutText(readout(schemeUnder(at[0]), at[0], at[1]));
    });
    canvas.addEventListener("click", (e) => { if (view.mode === "wipe") { const at = pixelAt(e); if (at) { view.wipe = at[0] / W; $("xs-wipe").value = String(view.wipe); render(); } } });
    document.addEventListener("keydown", (e) => {
      if (e.target && e.target.tagName === "SELECT") return;
      if (e.key === "+" || e.key === "=") setStops(view.stops + 0.25);
      else if (e.key === "-" || e.key === "_") setStops(view.stops - 0.25);
      else if (e.key === "0") setStops(0);
      else if (e.key === "f" || e.key === "F") { view.flipped = !view.flipped; if (view.mode !== "flip") { view.mode = "flip"; $("xs-mode").value = "flip"; } render(); }
    });
  }

  // --- self-test (tests/report/report_browser_test.cpp) -----------------------------------------------------------
  function selftest(spec) {
    const log = [], fail = (m) => log.push("FAIL " + m);
    let checks = 0;
    const check = (ok, message) => { ++checks; if (!ok) fail(message); };
    const bitsEqual = (a, b) => XsDecode.bitsOf(a) === b >>> 0;
    for (const c of spec.pixels) {
      const s = byName.get(c.scheme);
      if (!s) { fail("no scheme " + c.scheme); continue; }
      // Through the real handler: zoom 4, point at the pixel's centre.
      view.zoom = 4; view.mode = "single"; view.a = schemes.indexOf(s); render();
      const rect = canvas.getBoundingClientRect();
      canvas.dispatchEvent(new MouseEvent("mousemove", { clientX: rect.left + (c.x + 0.5) * 4, clientY: rect.top + (c.y + 0.5) * 4, bubbles: true }));
      const text = $("xs-readout").textContent;
      check(text.includes(`x ${c.x}  y ${c.y}`), `${c.scheme} (${c.x}, ${c.y}): readout shows another pixel: ${text.split("\n")[0]}`);
      for (const code of c.codes) check(text.includes(code), `${c.scheme} (${c.x}, ${c.y}): code ${code} not in readout`);
      const r = readout(s, c.x, c.y);
      for (let k = 0; k < 3; ++k) {
        check(bitsEqual(r.radiance[k], c.radiance[k]), `${c.scheme} (${c.x}, ${c.y}) radiance[${k}] ${r.radiance[k]} != bits ${c.radiance[k].toString(16)}`);
        check(bitsEqual(r.reference[k], c.reference[k]), `${c.scheme} (${c.x}, ${c.y}) reference[${k}] ${r.reference[k]} != bits ${c.reference[k].toString(16)}`);
      }
      check(Math.abs(r.errorStops - c.error_stops) <= 1e-9 || r.errorStops === c.error_stops, `${c.scheme} (${c.x}, ${c.y}) error ${r.errorStops} stops != ${c.error_stops}`);
      if (c.display) {  // the frame's display PNG at stops 0 (no bloom in the compare frames' check; see the test)
        const out = [0, 0, 0];
        view.display = "halo"; view.stops = 0;
        shade(s, c.y * W + c.x, out);
        check(out.join() === c.display.join(), `${c.scheme} (${c.x}, ${c.y}) display ${out} != ${c.display}`);
      }
    }
    // +1 stop doubles the linear value before the display transform, for every scheme and a sweep of pixels.
    for (const s of schemes) {
      for (let p = 0; p < N; p += 97) {
        for (const stops of [-3, -0.25, 0, 1.5, 6]) {
          for (let c = 0; c < 3; ++c) {
            const v = linearInput(s, p, c, stops), v1 = linearInput(s, p, c, stops + 1);
            if (!(v1 === 2 * v)) { check(false, `${s.name} pixel ${p}: ${v} at ${stops} stops, ${v1} at +1`); }
          }
        }
      }
      ++checks;
    }
    // Through the UI: the + key moves the slider by a quarter stop, four presses by one stop.
    setStops(0);
    for (let i = 0; i < 4; ++i) document.dispatchEvent(new KeyboardEvent("keydown", { key: "+" }));
    check(view.stops === 1 && $("xs-stops").value === "1", `four '+' presses give ${view.stops} stops`);
    setStops(0);
    // The wipe shows both schemes: left of the split is A's image, right of it B's.
    const a = byName.get(spec.wipe.a), b = byName.get(spec.wipe.b);
    view.zoom = 1; view.mode = "wipe"; view.display = "halo"; view.zebra = false; view.a = schemes.indexOf(a); view.b = schemes.indexOf(b); view.wipe = 0.5; render();
    const wiped = backingCtx.getImageData(0, 0, W, H).data;
    const split = Math.round(0.5 * W);
    let leftA = true, rightB = true, differs = false;
    const out = [0, 0, 0];
    for (let y = 0; y < H; ++y) for (let x = 0; x < W; ++x) {
      const p = y * W + x, s = x < split ? a : b, q = shade(s, p, out);
      void q;
      const same = wiped[4 * p] === out[0] && wiped[4 * p + 1] === out[1] && wiped[4 * p + 2] === out[2];
      if (x < split) leftA &&= same; else rightB &&= same;
      const other = [0, 0, 0]; shade(s === a ? b : a, p, other);
      if (other.join() !== out.join()) differs = true;
    }
    check(leftA, "wipe: the left half is not scheme A's image");
    check(rightB, "wipe: the right half is not scheme B's image");
    check(differs, `wipe: ${a.name} and ${b.name} look identical, the test shows nothing`);
    check(consoleErrors.length === 0, "console errors: " + consoleErrors.join(" | "));
    const failures = log.length;
    document.title = failures === 0 ? `xs-selftest PASS ${checks} checks` : `xs-selftest FAIL ${failures} of ${checks}`;
    $("xs-selftest-log").hidden = false;
    $("xs-selftest-log").textContent = log.join("\n") || "all checks passed";
  }

  async function main() {
    const start = performance.now();
    $("xs-scene").textContent = summary.scene;
    $("xs-subtitle").textContent = `${W}×${H}, ${summary.msaa}× MSAA, frame exposure ${summary.exposure_stops.toFixed(3)} stops (${summary.exposure === "auto" ? "metered on fp32" : "fixed"}); ${schemes.length} schemes; the slider adds stops to the frame's exposure.`;
    for (const blob of meta.blobs) {
      const s = byName.get(blob.scheme);
      s.words[blob.target] = unshuffle(await inflate($(blob.element)), blob.words);
    }
    for (const s of schemes) s.exposed = reconstructAll(s);
    const loaded = performance.now() - start;
    document.body.dataset.loadMs = loaded.toFixed(0);
    $("xs-status").textContent = `Decoded ${meta.blobs.length} render targets in ${(loaded / 1000).toFixed(2)} s. Keys: + − change exposure by ¼ stop, 0 resets, F flips A/B. Click the image to move the wipe.`;
    wire();
    view.zoom = fitZoom();
    // A view can be named in the hash: #a=8bit&b=fp32&mode=wipe&stops=6&display=error&zebra=1&zoom=4.
    if (!location.hash.startsWith("#selftest=")) {
      const q = new URLSearchParams(location.hash.slice(1));
      const pick = (name) => schemes.findIndex((s) => s.name === name);
      if (pick(q.get("a")) >= 0) view.a = pick(q.get("a"));
      if (pick(q.get("b")) >= 0) view.b = pick(q.get("b"));
      if (["single", "wipe", "flip"].includes(q.get("mode"))) view.mode = q.get("mode");
      if (["halo", "srgb", "falsecolor", "error"].includes(q.get("display"))) view.display = q.get("display");
      if (q.has("stops") && Number.isFinite(+q.get("stops"))) view.stops = Math.max(-20, Math.min(20, Math.round(+q.get("stops") * 4) / 4));
      if (q.get("zebra") === "1") view.zebra = true;
      if ([1, 2, 3, 4, 5, 6, 8, 10, 12, 16, 32].includes(+q.get("zoom"))) view.zoom = +q.get("zoom");
    }
    $("xs-a").value = String(view.a); $("xs-b").value = String(view.b); $("xs-mode").value = view.mode;
    $("xs-display").value = view.display; $("xs-stops").value = String(view.stops); $("xs-zebra").checked = view.zebra;
    $("xs-zoom").value = String(view.zoom);
    buildTable();
    render();
    document.body.dataset.readyMs = performance.now().toFixed(0);  // since navigation start: parse + decode + first frame
    errorPlot();
    levelsPlot();
    document.body.dataset.doneMs = performance.now().toFixed(0);
    const hash = location.hash;
    if (hash.startsWith("#selftest=")) selftest(JSON.parse(atob(decodeURIComponent(hash.slice(10)))));
    else if (!document.title.startsWith("xs-")) document.title = `xenoscope report: ${summary.scene}`;
  }
  main().catch((e) => { consoleErrors.push(String(e)); $("xs-status").textContent = "Error: " + e; document.title = "xs-error " + e; });
})();

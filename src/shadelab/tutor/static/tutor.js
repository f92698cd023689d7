// shadelab tutor page: a front end only. Every picture comes from the Python
// renderer over the WebSocket; this script shows them and sends parameters.
"use strict";

const TUTOR_BY_PATH = {
  "/": "light_material", "/light-material": "light_material", "/light-position": "light_position",
  "/shading": "shading", "/color": "color",
};

// Public for tests and benchmarks: counters and timings, no behaviour.
const S = window.shadelab = {
  tutor: TUTOR_BY_PATH[location.pathname] || "light_material",
  ws: null, ready: false, seq: 0, specs: {}, meta: {}, values: {}, state: null,
  frames: {}, frameSeq: {}, errors: [], latencies: [], script: null, pending: [],
  dragging: null, paintTimes: [], sentAt: new Array(4096),
};

const $ = (sel, root = document) => root.querySelector(sel);
function el(tag, attrs = {}, ...kids) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (k === "class") e.className = v;
    else if (k === "text") e.textContent = v;
    else if (k.startsWith("on")) e.addEventListener(k.slice(2), v);
    else if (v !== undefined && v !== null && v !== false) e.setAttribute(k, v === true ? "" : v);
  }
  for (const k of kids) if (k !== null && k !== undefined) e.append(k);
  return e;
}

// ---------------------------------------------------------------- connection
function send(msg, track) {
  if (!S.ws || S.ws.readyState !== 1) return 0;
  msg.seq = ++S.seq;
  S.sentAt[msg.seq % 4096] = performance.now();
  if (track) S.pending.push({ seq: msg.seq, t: performance.now(), view: track });
  S.ws.send(JSON.stringify(msg));
  return msg.seq;
}

S.send = (msg) => send(msg, "");

function connect() {
  const ws = new WebSocket(`${location.protocol === "https:" ? "wss" : "ws"}://${location.host}/ws`);
  ws.binaryType = "arraybuffer";
  S.ws = ws;
  ws.onopen = () => {
    $("#conn").textContent = "connected"; $("#conn").className = "conn ok";
    send({ type: "hello", tutor: S.tutor });
  };
  ws.onclose = () => {
    S.ready = false;
    $("#conn").textContent = "disconnected: reload to reconnect"; $("#conn").className = "conn bad";
  };
  ws.onmessage = (ev) => {
    if (typeof ev.data === "string") onText(JSON.parse(ev.data));
    else onFrame(ev.data);
  };
}

function onText(msg) {
  if (msg.type === "hello") {
    S.specs = msg.specs; S.meta = msg;
    build(msg);
    S.ready = true;
    if (new URLSearchParams(location.search).has("model")) loadServerModel();
  } else if (msg.type === "state") {
    if (msg.code === undefined && S.state) msg.code = S.state.code;   // same lines, new numbers
    S.state = msg; S.values = msg.values;
    if (UI.update) UI.update(msg);
  } else if (msg.type === "error") {
    S.errors.push(msg);
    toast(msg.message);
  } else if (msg.type === "script") {
    showScript(msg.text);
  }
}

// shadelab view MODEL: the server holds the model as OBJ text; load it as an upload
async function loadServerModel() {
  const r = await fetch("/api/model", { cache: "no-store" });
  if (!r.ok) { toast("no model on the server"); return; }
  const m = await r.json();
  send({ type: "obj", name: m.name, text: m.text }, "screen");
}

// 0.25 -> "1/4": how much of the full side a reduced frame has
function reducedFraction(scale) {
  const k = scale > 0 ? Math.round(1 / scale) : 0;
  return k > 1 && Math.abs(k * scale - 1) < 0.01 ? `1/${k}` : `${Math.round(100 * (scale || 0))} %`;
}

const decoders = {};
function onFrame(buf) {
  const tRecv = performance.now();
  const dv = new DataView(buf);
  const n = dv.getUint32(0);
  const head = JSON.parse(new TextDecoder().decode(new Uint8Array(buf, 4, n)));
  const blob = new Blob([new Uint8Array(buf, 4 + n)], { type: head.mime });
  const view = head.view;
  const order = (decoders[view] = (decoders[view] || 0) + 1);
  head.t_recv = tRecv;
  createImageBitmap(blob).then((bmp) => {
    head.t_decoded = performance.now();
    if (order !== decoders[view]) { bmp.close(); return; }   // a newer frame is already decoded
    const canvas = document.querySelector(`canvas[data-view="${view}"]`);
    if (canvas) {
      if (head.reduced) {
        // the server is busy and drew this view at reduced size: stretch it over the canvas
        canvas.getContext("2d").drawImage(bmp, 0, 0, canvas.width, canvas.height);
      } else {
        if (canvas.width !== bmp.width || canvas.height !== bmp.height) {
          canvas.width = bmp.width; canvas.height = bmp.height;
        }
        canvas.getContext("2d").drawImage(bmp, 0, 0);
      }
      const load = document.getElementById("load");
      if (load && (head.reduced || view === load.dataset.view)) {
        load.dataset.view = view;
        load.textContent = head.reduced
          ? `server busy: drawn at ${head.width}\u00d7${head.height} (${reducedFraction(head.scale)} size), enlarged`
          : "";
      }
      canvas.dataset.drawn = "1";                   // no "preparing" text over it from now on
    }
    bmp.close();
    // on screen at the next animation frame (a hidden tab has none: count it now)
    if (document.hidden) painted(view, head); else requestAnimationFrame(() => painted(view, head));
  });
}

let perfShown = 0;
function painted(view, head) {
  const now = performance.now();
  S.frames[view] = (S.frames[view] || 0) + 1;
  S.frameSeq[view] = head.seq;
  S.paintTimes.push({ view, t: now, seq: head.seq, mime: head.mime, render_ms: head.render_ms, encode_ms: head.encode_ms,
                      server_ms: head.server_ms, decode_ms: head.t_decoded - head.t_recv,
                      paint_ms: now - head.t_decoded,
                      round_ms: head.t_recv - S.sentAt[head.seq % 4096] });
  if (S.paintTimes.length > 2000) S.paintTimes.splice(0, 1000);
  const keep = [];
  for (const p of S.pending) {
    if (p.view === view && p.seq <= head.seq) S.latencies.push(now - p.t);
    else if (now - p.t < 10000) keep.push(p);
  }
  S.pending = keep;
  if (now - perfShown > 250) {                     // a footer that does not cost a layout per frame
    perfShown = now;
    $("#perf").textContent = `${view}: render ${head.render_ms.toFixed(1)} ms` +
      (S.latencies.length ? `, drag to frame ${S.latencies[S.latencies.length - 1].toFixed(0)} ms` : "");
  }
}

let toastTimer = 0;
function toast(text) {
  const t = $("#toast");
  t.textContent = text; t.hidden = false;
  clearTimeout(toastTimer);
  toastTimer = setTimeout(() => { t.hidden = true; }, 4000);
}
function help(text) { $("#help").textContent = text || "\u00a0"; }

// ---------------------------------------------------------------- shared widgets
const UI = {};

function viewPane(title, view, size, opts = {}) {
  const canvas = el("canvas", { class: "view " + (opts.pick ? "pick" : "drag"), width: size,
                                height: size, "data-view": view });
  if (opts.w) { canvas.width = opts.w; canvas.height = opts.h; }
  const pane = el("section", { class: "pane", id: `pane-${view}` },
                  el("h2", {}, title, el("small", { text: opts.hint || "" })), canvas);
  if (opts.rotate) dragToRotate(canvas, opts.rotate);
  if (opts.pick) canvas.addEventListener("pointerdown", (e) => {
    const r = canvas.getBoundingClientRect();
    const u = Math.min(1, Math.max(0, (e.clientX - r.left) / r.width));
    const v = Math.min(1, Math.max(0, (e.clientY - r.top) / r.height));
    send({ type: "click", view, u, v }, view);
  });
  return pane;
}

function dragToRotate(canvas, view) {
  let last = null;
  canvas.addEventListener("pointerdown", (e) => {
    last = [e.clientX, e.clientY];
    canvas.setPointerCapture(e.pointerId);
    S.dragging = view;
  });
  canvas.addEventListener("pointermove", (e) => {
    if (!last) return;
    const dx = e.clientX - last[0], dy = e.clientY - last[1];
    if (!dx && !dy) return;
    last = [e.clientX, e.clientY];
    const target = view === "shading" ? "flat" : view;
    send({ type: "rotate", view, dx, dy }, target);
  });
  const end = () => { last = null; S.dragging = null; };
  canvas.addEventListener("pointerup", end);
  canvas.addEventListener("pointercancel", end);
}

function fmt(v, digits) {
  if (typeof v !== "number") return String(v);
  const t = v.toFixed(digits);
  return /^-0\.?0*$/.test(t) ? t.slice(1) : t;
}

function specOf(key) { return S.specs[key]; }
function rangeHelp(key, idx) {
  const sp = specOf(key);
  if (!sp) return "";
  const i = idx === null || idx === undefined ? 0 : idx;
  const name = idx === null || idx === undefined ? key : `${key}[${idx}]`;
  let range = sp.kind === "cutoff" ? "0..90 or 180" : sp.kind === "bool" ? "GL_FALSE / GL_TRUE"
    : `${fmt(sp.lo[i], sp.digits)}..${fmt(sp.hi[i], sp.digits)}`;
  return `${name}: ${sp.help[i]}   [${range}]`;
}

// ---------------------------------------------------------------- the command window
function highlight(text) {
  const frag = document.createDocumentFragment();
  const hash = text.indexOf("#");
  const code = hash >= 0 ? text.slice(0, hash) : text;
  const re = /\b(glu?t?[A-Z]\w*)\b|\b(GL_\w+)\b/g;
  let at = 0, m;
  while ((m = re.exec(code))) {
    if (m.index > at) frag.append(code.slice(at, m.index));
    frag.append(el("span", { class: m[1] ? "fn" : "enum", text: m[0],
                             style: m[2] ? "color: var(--enum)" : null }));
    at = m.index + m[0].length;
  }
  frag.append(code.slice(at));
  if (hash >= 0) frag.append(el("span", { class: "com", text: text.slice(hash) }));
  return frag;
}

function codeSignature(lines) {
  return lines.map((parts) => parts.map((p) => (typeof p === "string" ? p : `\u0001${p[0]}[${p[1]}]`)).join("")).join("\n");
}

function renderCode(pre, lines) {
  const sig = codeSignature(lines);
  if (pre.dataset.sig === sig) {                 // same program: update numbers in place
    for (const span of pre.querySelectorAll("[data-key]")) {
      if (span.classList.contains("hot")) continue;
      const v = lineValue(span.dataset.key, span.dataset.idx);
      if (v !== undefined && span.textContent !== v) span.textContent = v;
    }
    return;
  }
  pre.dataset.sig = sig;
  pre.textContent = "";
  for (const parts of lines) {
    for (const p of parts) {
      if (typeof p === "string") { pre.append(highlight(p)); continue; }
      const [key, idx, text] = p;
      const sp = specOf(key);
      const span = el("span", { class: sp && sp.kind === "bool" ? "bool" : "num", text,
                                "data-key": key, "data-idx": idx === null ? "" : idx });
      pre.append(span);
      attachNumber(span);
    }
    pre.append("\n");
  }
}

function lineValue(key, idxText) {
  const sp = specOf(key);
  let v = S.values[key];
  if (v === undefined || !sp) return undefined;
  if (idxText !== "" && idxText !== undefined) v = v[Number(idxText)];
  if (sp.kind === "bool") return v ? "GL_TRUE" : "GL_FALSE";
  return fmt(v, sp.digits);
}

function attachNumber(span) {
  const key = span.dataset.key;
  const idx = span.dataset.idx === "" ? null : Number(span.dataset.idx);
  const sp = specOf(key);
  const name = idx === null ? key : `${key}[${idx}]`;
  span.addEventListener("pointerenter", () => help(rangeHelp(key, idx)));
  span.addEventListener("pointerleave", () => { if (!span.classList.contains("hot")) help(""); });
  if (sp.kind === "bool") {
    span.addEventListener("click", () => {
      const cur = idx === null ? S.values[key] : S.values[key][idx];
      const v = cur ? 0 : 1;
      span.textContent = v ? "GL_TRUE" : "GL_FALSE";
      setLocal(key, idx, v);
      send({ type: "set", params: { [name]: v } }, "screen");
    });
    return;
  }
  let start = null;
  span.addEventListener("pointerdown", (e) => {
    const cur = idx === null ? S.values[key] : S.values[key][idx];
    start = { y: e.clientY, v: cur, last: cur };
    span.setPointerCapture(e.pointerId);
    span.classList.add("hot");
    help(rangeHelp(key, idx));
    e.preventDefault();
  });
  span.addEventListener("pointermove", (e) => {
    if (!start) return;
    const i = idx === null ? 0 : idx;
    const fine = e.shiftKey ? 0.1 : 1;
    let raw = (sp.kind === "cutoff" && start.v === 180 ? 90.25 : start.v)
      + (start.y - e.clientY) * sp.step * fine;
    let v;
    if (sp.kind === "cutoff") v = raw > 90 ? 180 : Math.max(0, raw);
    else v = Math.min(sp.hi[i], Math.max(sp.lo[i], raw));
    const p = Math.pow(10, sp.digits);
    v = Math.round(v * p) / p;
    if (v === start.last) return;
    start.last = v;
    span.textContent = fmt(v, sp.digits);
    setLocal(key, idx, v);
    send({ type: "set", params: { [name]: v } }, "screen");
  });
  const end = () => { start = null; span.classList.remove("hot"); };
  span.addEventListener("pointerup", end);
  span.addEventListener("pointercancel", end);
}

function setLocal(key, idx, v) {
  if (idx === null) S.values[key] = v; else S.values[key][idx] = v;
}

// ---------------------------------------------------------------- the script dialog
function showScript(text) {
  S.script = text;
  if (navigator.clipboard && navigator.clipboard.writeText) navigator.clipboard.writeText(text).catch(() => {});
  const d = $("#script-dialog");
  $("#script-text").value = text;
  const a = $("#script-download");
  if (a.href.startsWith("blob:")) URL.revokeObjectURL(a.href);
  a.href = URL.createObjectURL(new Blob([text], { type: "text/x-python" }));
  a.download = `${S.tutor}.py`;
  if (!d.open) d.showModal();
  $("#script-text").select();
}

// ---------------------------------------------------------------- GL tutors
function prettyName(n) { return n.replace(/_/g, " "); }

function buildGL(meta) {
  const app = $("#app");
  const lm = S.tutor === "light_material";
  const size = meta.size || 512;
  const screen = viewPane("Screen-space view", "screen", size, { rotate: "screen", hint: "drag to rotate the model" });
  const world = viewPane("World-space view", "world", size, { rotate: "world", hint: "drag to orbit, wheel to zoom" });
  world.querySelector("canvas").addEventListener("wheel", (e) => {
    e.preventDefault();
    const w = S.values.world;
    if (!w) return;
    const sp = specOf("world");
    const d = Math.min(sp.hi[2], Math.max(sp.lo[2], Math.round(w[2] * Math.exp(e.deltaY * 0.001) * 100) / 100));
    if (d !== w[2]) { w[2] = d; send({ type: "set", params: { "world[2]": d } }, "world"); }
  }, { passive: false });

  const tabs = el("div", { class: "tabs", id: "pages" });
  for (const p of meta.pages) {
    tabs.append(el("button", { "data-page": p, text: p, onclick: () => send({ type: "page", name: p }) }));
  }
  const model = el("select", { id: "model", title: "Model" });
  for (const m of meta.models) model.append(el("option", { value: m, text: m }));
  model.append(el("option", { value: "obj", text: "OBJ file…", id: "model-obj" }));
  const file = el("input", { type: "file", accept: ".obj", id: "obj-file", hidden: true });
  model.addEventListener("change", () => {
    if (model.value === "obj" && !(S.state && S.state.obj)) { file.click(); return; }
    send({ type: "model", name: model.value }, "screen");
  });
  file.addEventListener("change", async () => {
    const f = file.files[0];
    if (!f) return;
    if (f.size > 8 * 1024 * 1024 - 1024) { toast(`${f.name}: larger than 8 MiB`); return; }
    send({ type: "obj", name: f.name, text: await f.text() }, "screen");
    file.value = "";
  });
  const preset = el("select", { id: "preset", title: "Material presets" },
                    el("option", { value: "", text: "Material presets…" }));
  for (const p of meta.presets) preset.append(el("option", { value: p, text: prettyName(p) }));
  preset.addEventListener("change", () => {
    if (preset.value) send({ type: "preset", name: preset.value }, "screen");
    preset.value = "";
  });
  const toolbar = el("div", { class: "toolbar" });
  if (meta.pages.length > 1) toolbar.append(el("label", { text: "Page" }), tabs);
  toolbar.append(el("label", { text: "Model" }), model, file);
  if (lm) toolbar.append(preset);
  toolbar.append(el("button", { id: "reset", text: "Reset", onclick: () => send({ type: "reset" }, "screen") }),
                 el("button", { id: "copy", class: "primary", text: "Copy script",
                                onclick: () => send({ type: "script" }) }));
  const exact = el("input", { type: "checkbox", id: "png-frames" });
  exact.addEventListener("change", () => send({ type: "format", value: exact.checked ? "png" : "jpeg" }));
  toolbar.append(el("label", { class: "switch", title: "JPEG is smaller; PNG shows the exact pixels glReadPixels gives" },
                    exact, "exact pixels (PNG)"));
  const pre = el("pre", { class: "code", id: "code" });
  const extra = el("div", { class: "toolbar" });
  if (!lm) {
    const box = el("input", { type: "checkbox", id: "light-first" });
    box.addEventListener("change", () => send({ type: "set", params: { light_first: box.checked ? 1 : 0 } }, "screen"));
    extra.append(el("label", { class: "switch" }, box,
      "glLightfv(GL_POSITION) before gluLookAt: a light fixed to the eye"));
  }
  const info = el("div", { class: "info", id: "info" });
  const cmd = el("section", { class: "pane", id: "pane-code" },
    el("h2", {}, "Command manipulation window", el("small", { text: "" })), toolbar, extra, pre,
    el("p", { class: "hint", text: "Click a number and drag up or down to change it (Shift: finer). " +
      "GL_TRUE / GL_FALSE: click to toggle. The code is Python: Copy script reproduces this frame." }),
    info);
  app.append(el("div", { class: "col" }, el("div", { class: "row" }, screen, world)), cmd);

  UI.update = (st) => {
    renderCode(pre, st.code);
    const key = [st.page, st.model, st.obj, st.values.light_first, st.info.light, st.info.frame].join("|");
    if (key === info.dataset.key) return;          // nothing else changed: leave the DOM alone
    info.dataset.key = key;
    for (const b of tabs.children) b.classList.toggle("active", b.dataset.page === st.page);
    model.value = st.model;
    $("#model-obj").textContent = st.obj ? `OBJ: ${st.obj}` : "OBJ file…";
    const lf = $("#light-first");
    if (lf) lf.checked = !!st.values.light_first;
    info.textContent = "";
    info.append(el("b", { text: "Light: " }), st.info.light, el("br"),
                el("b", { text: "GL_POSITION is in " }), st.info.frame);
  };
}

// ---------------------------------------------------------------- generic controls
function controlsPanel(items, title, id) {
  const grid = el("div", { class: "controls", id });
  for (const it of items) {
    if (it.sep) { grid.append(el("div", { class: "sep" })); continue; }
    const sp = specOf(it.key);
    const idx = it.index === undefined ? null : it.index;
    const name = idx === null ? it.key : `${it.key}[${idx}]`;
    const i = idx === null ? 0 : idx;
    const label = el("label", { text: it.label, title: sp.help[i] });
    let input, out = el("output", { id: `out-${name}` });
    if (sp.kind === "choice") {
      input = el("select", { id: `ctl-${name}`, "data-key": name });
      for (const c of sp.choices) input.append(el("option", { value: c, text: (it.names && it.names[c]) || prettyName(c) }));
      input.addEventListener("change", () => send({ type: "set", params: { [name]: input.value } }, it.view || ""));
      out = el("span");
    } else if (sp.kind === "bool") {
      input = el("input", { type: "checkbox", id: `ctl-${name}`, "data-key": name });
      input.addEventListener("change", () => send({ type: "set", params: { [name]: input.checked ? 1 : 0 } }, it.view || ""));
      out = el("span");
    } else {
      const step = sp.kind === "int" ? 1 : Math.pow(10, -sp.digits);
      input = el("input", { type: "range", min: sp.lo[i], max: sp.hi[i], step, id: `ctl-${name}`, "data-key": name });
      input.addEventListener("input", () => {
        const v = Number(input.value);
        out.textContent = fmt(v, sp.digits);
        send({ type: "set", params: { [name]: v } }, it.view || "");
      });
    }
    input.addEventListener("pointerenter", () => help(rangeHelp(it.key, idx)));
    grid.append(label, input, out);
  }
  return el("section", { class: "pane" }, el("h2", {}, title), grid);
}

function updateControls(root) {
  for (const input of root.querySelectorAll("[data-key]")) {
    if (document.activeElement === input && input.type === "range" && S.dragging === "slider") continue;
    const name = input.dataset.key;
    const m = /^(\w+)(?:\[(\d+)\])?$/.exec(name);
    let v = S.values[m[1]];
    if (m[2] !== undefined && Array.isArray(v)) v = v[Number(m[2])];
    if (v === undefined) continue;
    const sp = specOf(m[1]);
    if (input.type === "checkbox") input.checked = !!v;
    else if (input.tagName === "SELECT") input.value = v;
    else {
      if (Number(input.value) !== v && !(input.matches(":active"))) input.value = v;
      const out = document.getElementById(`out-${name}`);
      if (out) out.textContent = fmt(v, sp.digits);
    }
  }
}

// ---------------------------------------------------------------- shading tutor
function buildShading(meta) {
  const app = $("#app");
  const row = el("div", { class: "row" });
  for (const [view, title] of [["flat", "Flat (per polygon)"], ["gouraud", "Gouraud (per vertex)"], ["phong", "Phong (per pixel)"]]) {
    const pane = viewPane(title, view, meta.size, { hint: "drag to rotate" });
    dragToRotate(pane.querySelector("canvas"), "shading");
    row.append(pane);
  }
  const mach = viewPane("Mach bands: centre-surround response", "mach", meta.size,
                        { w: meta.mach_width, h: meta.mach_height, pick: true, hint: "click to move the scan line" });
  const controls = controlsPanel(meta.controls, "Shading controls", "shading-controls");
  app.append(el("div", { class: "col" }, row, el("div", { class: "row" }, mach, controls)));
  UI.update = (st) => {
    updateControls(controls);
    const note = $("#pane-mach small");
    if (note && st.info) note.textContent = st.info.mach;
  };
}

// ---------------------------------------------------------------- colour tutor
function buildColor(meta) {
  const app = $("#app");
  const diagram = viewPane("CIE 1931 chromaticity diagram", "diagram", meta.size,
                           { w: meta.width, h: meta.height, pick: true, hint: "click to pick a chromaticity" });
  const modelSel = el("select", { id: "color-model" });
  for (const m of meta.models) modelSel.append(el("option", { value: m, text: meta.labels[m] }));
  const sliders = el("div", { class: "controls", id: "color-sliders" });
  const swatch = el("div", { class: "swatch", id: "swatch" });
  const table = el("table", { class: "models", id: "color-table" });
  const facts = el("div", { class: "facts", id: "color-facts" });
  let current = null;
  function buildSliders(model) {
    current = model;
    sliders.textContent = "";
    const sp = specOf(model);
    meta.components[model].forEach((label, i) => {
      const name = `${model}[${i}]`;
      const out = el("output", { id: `out-${name}` });
      const input = el("input", { type: "range", min: sp.lo[i], max: sp.hi[i], step: Math.pow(10, -sp.digits),
                                  id: `ctl-${name}`, "data-key": name });
      input.addEventListener("input", () => {
        out.textContent = fmt(Number(input.value), sp.digits);
        send({ type: "set", params: { [name]: Number(input.value) } }, "diagram");
      });
      input.addEventListener("pointerenter", () => help(rangeHelp(model, i)));
      sliders.append(el("label", { text: label }), input, out);
    });
    updateControls(sliders);
  }
  modelSel.addEventListener("change", () => { buildSliders(modelSel.value); send({ type: "set", params: { model: modelSel.value } }); });
  const whiteSel = el("select", { id: "color-white" });
  for (const w of specOf("white").choices) whiteSel.append(el("option", { value: w, text: `white ${w}` }));
  whiteSel.addEventListener("change", () => send({ type: "set", params: { white: whiteSel.value } }, "diagram"));
  const panel = el("section", { class: "pane", style: "min-width: 420px" },
    el("h2", {}, "Colour"),
    el("div", { class: "toolbar" }, el("label", { text: "Sliders in" }), modelSel, whiteSel),
    sliders, el("div", { style: "height: 10px" }), swatch, el("div", { style: "height: 10px" }), table,
    el("div", { style: "height: 8px" }), facts);
  app.append(diagram, panel);
  buildSliders(meta.models[0]);
  UI.update = (st) => {
    if (st.values.model !== current) { modelSel.value = st.values.model; buildSliders(st.values.model); }
    whiteSel.value = st.values.white;
    updateControls(sliders);
    swatch.style.background = st.swatch;
    table.textContent = "";
    for (const row of st.table) {
      const tr = el("tr", { class: row.model === st.values.model ? "active" : "" }, el("th", { text: row.label }));
      for (const v of row.values) tr.append(el("td", { text: v }));
      table.append(tr);
    }
    facts.textContent = "";
    for (const [k, v] of st.facts) facts.append(el("div", {}, el("b", { text: k }), v));
  };
}

// ---------------------------------------------------------------- before the first frame
// A view that has had no frame yet says why, instead of staying blank: the
// server's renderer may still be loading (or, the first time, compiling) its
// kernels; /api/status says how far that warm-up is.
let preparingTimer = 0;
function showPreparing() {
  clearTimeout(preparingTimer);
  const waiting = [...document.querySelectorAll("canvas[data-view]")]
    .filter((c) => !c.dataset.drawn);
  if (!waiting.length) return;
  fetch("/api/status", { cache: "no-store" }).then((r) => r.json()).then((st) => {
    const w = st.warm_up || {};
    const text = w.active ? `preparing the renderer, ${Math.round(100 * w.fraction)} %`
                          : "drawing the first frame\u2026";
    S.preparing = text;
    for (const c of waiting) {
      if (c.dataset.drawn) continue;
      const g = c.getContext("2d");
      g.fillStyle = "#000"; g.fillRect(0, 0, c.width, c.height);
      g.fillStyle = "#cfd8e6"; g.font = "15px 'DejaVu Sans', sans-serif"; g.textAlign = "center";
      g.fillText(text, c.width / 2, c.height / 2);
    }
  }).catch(() => {}).finally(() => { preparingTimer = setTimeout(showPreparing, 400); });
}

// ---------------------------------------------------------------- start
function build(meta) {
  $("#app").textContent = "";
  for (const a of document.querySelectorAll("#nav a")) a.classList.toggle("active", a.dataset.tutor === S.tutor);
  document.title = `shadelab tutor: ${$("#nav a.active").textContent}`;
  if (S.tutor === "light_material" || S.tutor === "light_position") buildGL(meta);
  else if (S.tutor === "shading") buildShading(meta);
  else buildColor(meta);
  showPreparing();
}

connect();

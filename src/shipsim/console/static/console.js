// shipsim bridge console: draws the state stream, sends orders. Plain JS, no build step.
// The wire protocol is SI (rad, m/s, 1/s, N, kg/s); display units use the factors the server
// sends in its hello message (from shipsim.units), never constants of this page. The page's
// controls are built from hello.controls (the vessel's capabilities and telegraph).
"use strict";

const $ = (id) => document.getElementById(id);
const SEC_PER_MIN = 60;      // rate of turn per minute, as on a bridge ROT indicator
const KILO = 1e-3;           // N -> kN, SI prefix
const TRACK_POINTS = 4000;   // track points kept for the chart
const STALE_AFTER = 1.0;     // [s] of wall time without a state message: data are stale
const STRIP_SECONDS = 300;   // [s] of simulated time in the strip charts
const STRIP_EVERY = 0.5;     // [s] simulated time between strip samples
const DRAW_EVERY = 200;      // [ms] between strip-chart redraws
const USER_HOLD = 1500;      // [ms] a control the user just touched is not overwritten
const RANGES_NM = [0.25, 0.5, 0.75, 1.5, 3, 6, 12];
const VECTOR_MIN = 6;        // [min] course-over-ground vector length: 6 minutes of travel

// Hooks for the page's other scripts (instructor.js, replay.js): each is called with the
// hello message, every state message, and (g, frame, state) when the chart is drawn.
const HOOKS = { hello: [], state: [], chart: [] };
window.shipsimHooks = HOOKS;

const view = {
  replay: null,
  hello: null, u: null, last: null, track: [], ws: null, role: "trainee", lastRx: 0,
  strips: [], stripLast: -Infinity, stripDrawn: 0, epoch: null, stale: true,
  chart: { range: 1.5, follow: true, centre: null, drag: null },
  touched: new Map(),
};

const INSTRUCTOR = location.pathname.replace(/\/$/, "") === "/instructor";
const TOKEN = new URLSearchParams(location.search).get("token") || "";

function fmt(value, digits) {
  return value === null || value === undefined || !isFinite(value) ? "—" : value.toFixed(digits);
}
const deg = (a) => (a === null || a === undefined ? null : a * view.u.deg_per_rad);
const deg360 = (a) => (a === null ? null : ((deg(a) % 360) + 360) % 360);
const rpm = (x) => (x === null || x === undefined ? null : x * view.u.rpm_per_rps);
const kn = (x) => (x === null || x === undefined ? null : x * view.u.kn_per_ms);
const imperial = () => $("imperial").checked;
const torqueOut = (x) => (x === null ? null : imperial() ? x * view.u.lbft_per_nm * KILO : x * KILO);
const fuelOut = (x) => (x === null || x === undefined ? null : imperial() ? x * view.u.lbh_per_kgs : x);
const heading3 = (a) => fmt(deg360(a), 1).padStart(5, "0");

function send(message) {
  if (view.stale || !view.ws || view.ws.readyState !== WebSocket.OPEN) return false;
  view.ws.send(JSON.stringify(message));
  return true;
}

// Slider orders: at most one of a kind per THROTTLE_MS, the latest always sent last (the
// server limits each connection's orders a second and drops the excess with an error).
const THROTTLE_MS = 100;
const throttled = new Map();
function sendThrottled(message) {
  const slot = throttled.get(message.type);
  if (slot) { slot.next = message; return; }
  send(message);
  const s = { next: null };
  throttled.set(message.type, s);
  const flush = () => {
    if (s.next) { send(s.next); s.next = null; setTimeout(flush, THROTTLE_MS); }
    else throttled.delete(message.type);
  };
  setTimeout(flush, THROTTLE_MS);
}

function showReply(m) {
  const el = $("msg");
  el.className = "msg " + m.type;
  if (m.type === "error") el.textContent = "refused: " + m.errors.join("; ");
  else if (m.type === "unavailable") el.textContent = m.reason;
  else if (m.type === "recorded") {
    el.textContent = `recorded ${m.samples} samples as ${m.name}`;
    $("record-link").innerHTML = `<a href="${m.url}" download>${m.name}</a>`;
  } else el.textContent = `${m.of}: done`;
}

function touch(el) { view.touched.set(el, performance.now()); }
// A field of an order being composed (typed, not yet sent with its "set" button) keeps the
// user's value until it is sent, however long that takes.
function compose(el) { el.addEventListener("input", () => { el.dataset.dirty = "1"; }); return el; }
function sent(...els) { for (const e of els) if (e) delete e.dataset.dirty; }
function untouched(el) {
  return el.dataset.dirty !== "1" && document.activeElement !== el &&
    !(performance.now() - (view.touched.get(el) || -1e9) < USER_HOLD);
}
function setIf(el, value) { if (el && untouched(el)) el.value = value; }

function el(tag, attrs, ...children) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs || {})) {
    if (k === "class") e.className = v; else if (k in e) e[k] = v; else e.setAttribute(k, v);
  }
  for (const c of children) e.append(c);
  return e;
}

// ---- hello: build the controls from hello.controls -----------------------------------------
function onHello(h) {
  view.hello = h; view.u = h.units; view.role = h.role;
  view.track = []; view.strips = []; view.stripLast = -Infinity;
  const v = h.vessel;
  $("vessel-title").textContent = `${v.title} (${v.name}, L = ${v.L_pp.toFixed(1)} m)`;
  $("role").textContent = h.role === "instructor" ? "instructor station" : "";
  $("instructor").hidden = h.role !== "instructor";
  const box = $("controls");
  box.innerHTML = "";
  for (const c of h.controls) {
    const build = BUILDERS[c.kind];
    if (build) box.append(build(c));
  }
  for (const b of document.querySelectorAll(".instr")) b.disabled = h.role !== "instructor";
  buildStrips();
  view.replay = h.replay || null;
  for (const f of HOOKS.hello) f(h);
  setStale(false);
}

function stepLabel(name) { return name.replace(/_/g, " "); }

const BUILDERS = {
  rudder(c) {
    const maxDeg = Math.floor(deg(c.max) + 0.01);  // 34.99999 -> 35
    const slider = el("input", { id: "rudder-slider", type: "range", min: -maxDeg, max: maxDeg,
                                 step: 1, value: 0 });
    slider.addEventListener("input", () => { touch(slider); orderRudder(Number(slider.value)); });
    const buttons = el("div", { class: "buttons", id: "rudder-buttons" });
    // hard over, 20, 10 each side and midships: only angles within the vessel's limit
    const steps = [...new Set([-maxDeg, -20, -10, 0, 10, 20, maxDeg])]
      .filter((d) => Math.abs(d) <= maxDeg).sort((a, b) => a - b);
    for (const d of steps) {
      const b = el("button", { type: "button", class: d < 0 ? "p" : (d > 0 ? "s" : "") },
                   d === 0 ? "midships" : (d < 0 ? `P${-d}` : `S${d}`));
      b.dataset.deg = String(d);
      b.addEventListener("click", () => orderRudder(d));
      buttons.append(b);
    }
    return el("fieldset", { class: "ctl", id: "ctl-rudder" }, el("legend", {}, "rudder"),
              el("label", {}, "order ", el("output", { id: "rudder-set" }, "0"), "°", slider),
              buttons);
  },
  autopilot() {
    const on = el("input", { id: "ap-engaged", type: "checkbox" });
    const hdg = el("input", { id: "ap-heading", type: "number", min: 0, max: 359.9, step: 1,
                              value: 0 });
    const send_ = () => {
      const d = ((Number(hdg.value) % 360) + 360) % 360;
      send({ type: "autopilot", engaged: on.checked, heading: d / view.u.deg_per_rad });
      sent(hdg);
    };
    on.addEventListener("change", () => { touch(on); send_(); });
    const set = el("button", { id: "btn-ap", type: "button" }, "set");
    set.addEventListener("click", () => { on.checked = true; touch(on); send_(); });
    hdg.addEventListener("input", () => touch(hdg));
  compose(hdg);
    return el("fieldset", { class: "ctl" }, el("legend", {}, "autopilot"),
              el("label", {}, on, " engaged"),
              el("label", {}, "set heading ", hdg, "°"), set,
              el("span", { id: "ap-status" }, "off"));
  },
  fuel_telegraph(c) { return telegraph(c, "fuel"); },
  engine_telegraph(c) { return telegraph(c, "rate"); },
  shaft(c) {
    const lo = rpm(c.min), hi = rpm(c.max);
    const s = el("input", { id: `shaft-${c.name}`, type: "range", min: lo.toFixed(1),
                            max: hi.toFixed(1), step: "any",
                            value: 0 });
    s.dataset.shaft = c.name;
    const out = el("output", { id: `shaft-${c.name}-set` }, "—");
    s.addEventListener("input", () => {
      touch(s);
      out.textContent = fmt(Number(s.value), 1);
      const combined = $("shaft-combined") ? $("shaft-combined").checked : true;
      const m = { type: "engine", rate: Number(s.value) / view.u.rpm_per_rps };
      if (!combined) m.shaft = c.name;
      send(m);
    });
    const parts = [el("legend", {}, `shaft ${c.name}`),
                   el("label", {}, out, " rpm", s)];
    if (c.name === "starboard") {
      const comb = el("input", { id: "shaft-combined", type: "checkbox", checked: true });
      comb.addEventListener("change", () => touch(comb));
      parts.push(el("label", {}, comb, " combined (one lever for both shafts)"));
    }
    return el("fieldset", { class: "ctl shaft" }, ...parts);
  },
  thruster(c) {
    const s = el("input", { id: `thruster-${c.name}`, type: "range", min: -100, max: 100,
                            step: 5, value: 0 });
    const out = el("output", { id: `thruster-${c.name}-set` }, "0");
    s.addEventListener("input", () => {
      touch(s);
      out.textContent = s.value;
      send({ type: "thruster", name: c.name, force: (Number(s.value) / 100) * c.max });
    });
    return el("fieldset", { class: "ctl" },
              el("legend", {}, `${c.name} thruster (${fmt(c.max * KILO, 0)} kN)`),
              el("label", {}, out, " % (+ stbd)", s));
  },
  wind(c) { return environmentControl(c, "from"); },
  current(c) { return environmentControl(c, "towards"); },
};

function telegraph(c, field) {
  const isFuel = field === "fuel";
  const box = el("div", { class: "telegraph", id: isFuel ? "fuel-telegraph" : "engine-telegraph" });
  for (const st of [...c.steps].reverse()) {  // ahead at the top, as on a telegraph
    const b = el("button", { type: "button", class: st.value < 0 ? "astern" : "" },
                 stepLabel(st.name));
    b.dataset.value = String(st.value);
    b.dataset.step = st.name;
    b.addEventListener("click", () => send({ type: "engine", [isFuel ? "fuel_flow" : "rate"]: st.value }));
    box.append(b);
  }
  const fine = el("input", { id: isFuel ? "fuel-fine" : "rpm-fine", type: "number",
                             step: isFuel ? 0.01 : 0.5 });
  const unit = el("span", { id: isFuel ? "fuel-fine-unit" : "rpm-fine-unit" }, isFuel ? "kg/s" : "rpm");
  fine.addEventListener("input", () => touch(fine));
  compose(fine);
  const set = el("button", { id: isFuel ? "btn-fuel" : "btn-rpm", type: "button" }, "set");
  set.addEventListener("click", () => {
    touch(fine);
    const x = Number(fine.value);
    if (isFuel) send({ type: "engine", fuel_flow: imperial() ? x / view.u.lbh_per_kgs : x });
    else send({ type: "engine", rate: x / view.u.rpm_per_rps });
    sent(fine);
  });
  const range = isFuel ? `${fmt(c.min, 2)}–${fmt(c.max, 3)} kg/s`
    : `${fmt(rpm(c.min), 0)}–${fmt(rpm(c.max), 0)} rpm`;
  return el("fieldset", { class: "ctl tele" },
            el("legend", {}, `${isFuel ? "fuel telegraph" : "engine telegraph"} (${range})`), box,
            el("label", {}, "fine order ", fine, unit, set));
}

function environmentControl(c, sense) {
  const sp = el("input", { id: `${c.kind}-speed`, type: "number", min: 0,
                           max: fmt(kn(c.max), 0), step: 0.5, value: 0 });
  const dir = el("input", { id: `${c.kind}-dir`, type: "number", min: 0, max: 359, step: 5,
                            value: 0 });
  sp.addEventListener("input", () => touch(sp));
  dir.addEventListener("input", () => touch(dir));
  compose(sp); compose(dir);
  const set = el("button", { id: `btn-${c.kind}`, type: "button", class: "instr" }, "set");
  // gusts about the mean wind: a spectrum of shipsim.Environment (none: steady)
  const gusts = c.kind === "wind" ? el("select", { id: "wind-gusts", class: "instr" }) : null;
  if (gusts) for (const g of ["none", "davenport", "harris", "api"]) gusts.add(new Option(g, g));
  if (gusts) { gusts.addEventListener("change", () => touch(gusts)); compose(gusts); }
  set.addEventListener("click", () => {
    touch(sp); touch(dir);
    const d = ((Number(dir.value) % 360) + 360) % 360;
    const m = { type: c.kind, speed: Number(sp.value) / view.u.kn_per_ms,
                direction: d / view.u.deg_per_rad };
    if (gusts) { touch(gusts); m.gusts = gusts.value; }
    send(m);
    sent(sp, dir, gusts);
  });
  return el("fieldset", { class: "ctl" }, el("legend", {}, `${c.kind} (direction ${sense})`),
            el("label", {}, sp, " kn"), el("label", {}, dir, ` ° ${sense}`),
            gusts ? el("label", {}, "gusts ", gusts) : "", set,
            view.role === "instructor" ? "" : el("small", {}, " instructor only"));
}

function orderRudder(d) {
  $("rudder-slider").value = String(d);
  $("rudder-set").textContent = String(d);
  const max = view.hello.vessel.max_rudder;  // the vessel's limit, not its rounded degrees
  sendThrottled({ type: "rudder", order: Math.max(-max, Math.min(max, d / view.u.deg_per_rad)) });
}

// ---- state: numbers, controls following the shared orders -----------------------------------
function onState(m) {
  view.lastRx = performance.now();
  if (view.stale) setStale(false);
  if (view.epoch !== null && m.epoch !== view.epoch) {
    view.track = []; view.strips = []; view.stripLast = -Infinity;
  }
  view.epoch = m.epoch;
  view.last = m;
  const s = m.state, d = m.derived, p = m.panel, o = m.orders, nav = m.nav;
  $("simtime").textContent = formatTime(m.t);
  $("heading").textContent = heading3(d.heading);
  $("rot").textContent = fmt(deg(s.r) * SEC_PER_MIN, 1);
  $("stw").textContent = fmt(kn(d.U), 2);
  $("sog").textContent = fmt(kn(nav.sog), 2);
  $("cog").textContent = heading3(nav.cog);
  $("drift").textContent = fmt(deg(d.beta), 1);
  $("rudder-actual").textContent = fmt(deg(s.delta), 1);
  $("rudder-order").textContent = fmt(deg(o.rudder), 1);
  const plant = view.hello.controls.some((c) => c.kind === "fuel_telegraph");
  $("shaft-rpm").textContent = fmt(rpm(p.shaft_rate), 1);
  $("engine-order").textContent = plant ? "—" : fmt(rpm(o.rate), 1);
  $("engine-rpm").textContent = fmt(rpm(p.engine_rate), 0);
  $("torque").textContent = fmt(torqueOut(p.torque), 1);
  $("engine-torque").textContent = fmt(torqueOut(p.engine_torque), 1);
  $("torque-limit").textContent = fmt(torqueOut(p.torque_limit), 1);
  $("thrust").textContent = fmt(p.thrust === null ? null : p.thrust * KILO, 1);
  $("fuel-flow").textContent = fmt(fuelOut(p.fuel_flow), imperial() ? 0 : 3);
  $("fuel-order").textContent = fmt(fuelOut(o.fuel_flow), imperial() ? 0 : 3);
  for (const e of document.querySelectorAll(".u-torque")) e.textContent = imperial() ? "k lb-ft" : "kN m";
  for (const e of document.querySelectorAll(".u-fuel")) e.textContent = imperial() ? "lb/h" : "kg/s";
  const fu = $("fuel-fine-unit");
  if (fu) fu.textContent = imperial() ? "lb/h" : "kg/s";
  $("shafts").innerHTML = m.shafts.length > 1 ? "<tr><th>shaft</th><th>order rpm</th><th>actual rpm</th></tr>" +
    m.shafts.map((sh) => `<tr><th>${sh.name}</th><td id="shaft-${sh.name}-order">${fmt(rpm(sh.order), 1)}</td>` +
      `<td id="shaft-${sh.name}-actual">${fmt(rpm(sh.actual), 1)}</td></tr>`).join("") : "";
  $("thrusters").innerHTML = m.thrusters.length ? "<tr><th>thruster</th><th>order kN</th><th>actual kN</th></tr>" +
    m.thrusters.map((t) => `<tr><th>${t.name}</th><td id="thr-${t.name}-order">${fmt(t.order * KILO, 1)}</td>` +
      `<td id="thr-${t.name}-actual">${fmt(t.actual * KILO, 1)}</td></tr>`).join("") : "";
  const w = m.environment.wind, cu = m.environment.current;
  $("wind-true").textContent = `${fmt(kn(w.speed), 1)} / ${fmt(deg360(w.direction), 0)}` +
    (w.gusts ? ` (now ${fmt(kn(w.gust_speed), 1)}, ${w.gusts})` : "");
  $("row-heel").hidden = !m.heel;
  if (m.heel) $("heel").textContent = `${fmt(Math.abs(deg(m.heel.phi)), 1)} ${m.heel.phi >= 0 ? "S" : "P"}`;
  $("row-ukc").hidden = !m.depth;
  if (m.depth) {
    $("ukc").textContent = `${fmt(m.depth.ukc, 2)} (h ${fmt(m.depth.h, 1)}, squat ${fmt(m.depth.squat, 2)})`;
  }
  $("wind-rel").textContent = `${fmt(kn(w.relative_speed), 1)} / ${fmt(deg360(w.relative_direction), 0)}`;
  $("current").textContent = `${fmt(kn(cu.speed), 1)} / ${fmt(deg360(cu.direction), 0)}`;
  syncControls(m);
  const clock = m.clock;
  $("btn-run").textContent = clock.paused ? "Start" : "Pause";
  $("btn-pause-all").textContent = clock.paused ? "start for all" : "pause for all";
  syncSpeedup(clock.speedup);
  $("btn-record").classList.toggle("on", m.recording);
  $("btn-record").textContent = m.recording ? "■ Stop recording" : "● Record";
  $("fault-rudder").classList.toggle("on", !!m.faults.rudder);
  $("fault-rudder").textContent = m.faults.rudder ? "clear rudder failure" : "rudder failure";
  const fault = $("fault");
  const faults = Object.keys(m.faults).map(faultLabel);
  if (m.fault) faults.push(m.fault);
  for (const f of HOOKS.state) f(m);
  fault.hidden = faults.length === 0;
  fault.textContent = faults.join("; ");
  drawLog(m.log);
  addTrack(s, m.t);
  addStrip(m);
  drawChart(m);
  drawRudder(s.delta, o.rudder);
  alarms(m);
}

// "shaft:port" -> "port shaft failure"; "steering_pump" -> "steering pump lost (half rate)"
function faultLabel(k) {
  const [kind, name] = k.split(":");
  if (kind === "steering_pump") return "steering pump lost (half rudder rate)";
  return name ? `${name} ${kind} failure` : `${kind} failure`;
}

function syncControls(m) {
  const o = m.orders;
  const rs = $("rudder-slider");
  if (rs && untouched(rs)) {
    const r = Math.round(deg(o.rudder));
    rs.value = String(r); $("rudder-set").textContent = String(r);
  }
  const ap = m.autopilot;
  $("ap-status").textContent = ap.engaged ? `holding ${heading3(ap.heading)}°` : "off";
  if (untouched($("ap-engaged"))) $("ap-engaged").checked = ap.engaged;
  if (ap.engaged) setIf($("ap-heading"), fmt(deg360(ap.heading), 0));
  for (const [id, value] of [["fuel-telegraph", o.fuel_flow], ["engine-telegraph", o.rate]]) {
    const box = $(id);
    if (!box) continue;
    for (const b of box.children) b.classList.toggle("on", Math.abs(Number(b.dataset.value) - value) < 1e-6);
  }
  if ($("fuel-fine")) setIf($("fuel-fine"), fmt(fuelOut(o.fuel_flow), imperial() ? 0 : 3));
  if ($("rpm-fine")) setIf($("rpm-fine"), fmt(rpm(o.rate), 1));
  const comb = $("shaft-combined");
  if (comb && untouched(comb)) comb.checked = o.combined;
  for (const sh of m.shafts) {
    const s = $(`shaft-${sh.name}`);
    if (s && sh.order !== null && untouched(s)) {
      s.value = String(rpm(sh.order)); $(`shaft-${sh.name}-set`).textContent = fmt(rpm(sh.order), 1);
    }
  }
  for (const t of m.thrusters) {
    const s = $(`thruster-${t.name}`);
    if (s && untouched(s)) {
      const pct = Math.round((100 * t.order) / t.max);
      s.value = String(pct); $(`thruster-${t.name}-set`).textContent = String(pct);
    }
  }
  for (const [k, e] of [["wind", m.environment.wind], ["current", m.environment.current]]) {
    setIf($(`${k}-speed`), fmt(kn(e.speed), 1));
    setIf($(`${k}-dir`), fmt(deg360(e.direction), 0));
  }
  setIf($("wind-gusts"), m.environment.wind.gusts || "none");
}

function describeOrder(e) {
  const o = e.order, u = view.u, parts = [];
  for (const [k, x] of Object.entries(o)) {
    if (typeof x !== "number") { parts.push(`${k} ${x}`); continue; }
    if (k === "order" || k === "heading" || k === "direction") parts.push(`${k} ${fmt(x * u.deg_per_rad, 1)}°`);
    else if (k === "rate") parts.push(`${fmt(x * u.rpm_per_rps, 1)} rpm`);
    else if (k === "fuel_flow") parts.push(`fuel ${fmt(x, 3)} kg/s`);
    else if (k === "force") parts.push(`${fmt(x * KILO, 1)} kN`);
    else if (k === "speed") parts.push(`${fmt(x * u.kn_per_ms, 1)} kn`);
    else parts.push(`${k} ${fmt(x, 2)}`);
  }
  return `${e.type} ${parts.join(", ")}`;
}

function drawLog(log) {
  const ol = $("log");
  const key = log.length ? log[0].seq : 0;
  if (ol.dataset.key === String(key)) return;
  ol.dataset.key = String(key);
  ol.innerHTML = "";
  for (const e of log) {
    ol.append(el("li", { class: e.role }, el("b", {}, formatTime(e.t)), ` ${e.who}: `,
                 describeOrder(e)));
  }
}

function syncSpeedup(factor) {
  const sel = $("speedup");
  if (document.activeElement === sel || Number(sel.value) === factor) return;
  if (![...sel.options].some((o) => Number(o.value) === factor)) {
    sel.add(new Option(`${factor}×`, String(factor)));
  }
  sel.value = [...sel.options].find((o) => Number(o.value) === factor).value;
}

function formatTime(t) {
  const h = Math.floor(t / 3600), mi = Math.floor((t % 3600) / 60), se = t % 60;
  return `${h}:${String(mi).padStart(2, "0")}:${se.toFixed(1).padStart(4, "0")}`;
}

function alarms(m) {
  const list = [];
  const ap = m.autopilot;
  if (ap.engaged) {
    const e = Math.abs(((deg(m.derived.heading - ap.heading) + 540) % 360) - 180);
    if (e > 10) list.push(`OFF HEADING ${fmt(e, 0)}°`);
  }
  const p = m.panel;
  if (p.torque_limit && p.engine_torque !== null && p.engine_torque >= 0.99 * p.torque_limit) {
    list.push("TORQUE LIMIT");
  }
  if (m.depth && m.depth.alarm) {
    list.push(m.depth.ukc === null ? "SHALLOW WATER (squat beyond its methods' range)"
      : `SHALLOW WATER UKC ${fmt(m.depth.ukc, 1)} m`);
  }
  $("alarms").textContent = list.join("  ");
}

// ---- stale data ---------------------------------------------------------------------------
function setStale(stale) {
  view.stale = stale;
  $("stale").hidden = !stale;
  document.body.classList.toggle("is-stale", stale);
  for (const e of document.querySelectorAll("#orders input, #orders button, #orders select, " +
    "#instructor input, #instructor button, #instructor select, header button, " +
    "header select, #replay button, #replay input")) {
    e.disabled = stale || (e.classList.contains("instr") && view.role !== "instructor") ||
      (view.replay !== null && !e.closest(".replay-ok"));  // a recording is not steered
  }
  $("conn").textContent = stale ? "offline" : "live";
  $("conn").className = stale ? "bad" : "ok";
}

setInterval(() => {
  const age = (performance.now() - view.lastRx) / 1000;
  if (!view.stale && age > STALE_AFTER) setStale(true);
  if (view.stale) $("stale-age").textContent = view.lastRx ? `last data ${fmt(age, 0)} s ago` : "";
}, 250);

// ---- strip charts -------------------------------------------------------------------------
const STRIPS = [
  { key: "speed", title: "speed [kn]", lines: [["STW", "#4fb3d9"], ["SOG", "#9ad17a"]],
    get: (m) => [kn(m.derived.U), kn(m.nav.sog)] },
  { key: "rpm", title: "shaft [rpm]", lines: [["actual", "#4fb3d9"], ["order", "#e7a33e"], ["port", "#e0524c"]],
    get: (m) => [rpm(m.panel.shaft_rate), m.shafts.length && m.shafts[0].order !== null ? rpm(m.shafts[0].order) : null,
                 m.shafts.length > 1 ? rpm(m.shafts[1].actual) : null] },
  // the engine's torque against its limit on a plant vessel, else the propeller's torque
  { key: "torque", title: "torque [kN m]", lines: [["torque", "#4fb3d9"], ["limit", "#e0524c"]],
    get: (m) => [(m.panel.engine_torque ?? m.panel.torque) === null ? null
                   : (m.panel.engine_torque ?? m.panel.torque) * KILO,
                 m.panel.torque_limit === null ? null : m.panel.torque_limit * KILO] },
  { key: "fuel", title: "fuel [kg/s]", lines: [["actual", "#4fb3d9"], ["order", "#e7a33e"]],
    get: (m) => [m.panel.fuel_flow, m.orders.fuel_flow] },
  { key: "rudder", title: "rudder [°]", lines: [["angle", "#4fb3d9"], ["order", "#e7a33e"]],
    get: (m) => [deg(m.state.delta), deg(m.orders.rudder)] },
  { key: "heading", title: "heading [°]", lines: [["heading", "#4fb3d9"], ["COG", "#9ad17a"]],
    // unwrapped (psi itself, COG taken nearest to it): no jump at north
    get: (m) => [deg(m.state.psi),
                 deg(m.state.psi + Math.atan2(Math.sin(m.nav.cog - m.state.psi),
                                              Math.cos(m.nav.cog - m.state.psi)))] },
];

function buildStrips() {
  const box = $("strips");
  box.innerHTML = "";
  for (const st of STRIPS) {
    const c = el("canvas", { id: `strip-${st.key}`, width: 370, height: 92 });
    box.append(c);
  }
}

function addStrip(m) {
  if (m.t - view.stripLast < STRIP_EVERY && m.t >= view.stripLast) return;
  view.stripLast = m.t;
  view.strips.push([m.t, STRIPS.map((st) => st.get(m))]);
  while (view.strips.length && view.strips[0][0] < m.t - STRIP_SECONDS) view.strips.shift();
  const now = performance.now();
  if (now - view.stripDrawn < DRAW_EVERY) return;
  view.stripDrawn = now;
  STRIPS.forEach((st, k) => drawStrip(st, k, m.t));
}

function drawStrip(st, k, tEnd) {
  const c = $(`strip-${st.key}`), g = c.getContext("2d"), W = c.width, H = c.height;
  const data = view.strips, left = 40, top = 14, w = W - left - 6, h = H - top - 14;
  g.clearRect(0, 0, W, H);
  let lo = Infinity, hi = -Infinity;
  for (const [, vals] of data) for (const x of vals[k]) if (x !== null && isFinite(x)) { lo = Math.min(lo, x); hi = Math.max(hi, x); }
  g.fillStyle = "#7b8a99"; g.font = "11px sans-serif";
  g.fillText(st.title, left, 10);
  st.lines.forEach(([name, col], i) => { g.fillStyle = col; g.fillText(name, W - 150 + i * 50, 10); });
  if (!isFinite(lo)) { g.fillStyle = "#7b8a99"; g.fillText("—", left + w / 2, top + h / 2); return; }
  if (hi - lo < 1e-6) { hi += 0.5; lo -= 0.5; }
  const pad = 0.08 * (hi - lo); lo -= pad; hi += pad;
  const t0 = tEnd - STRIP_SECONDS;
  const px = (t) => left + ((t - t0) / STRIP_SECONDS) * w, py = (x) => top + h - ((x - lo) / (hi - lo)) * h;
  g.strokeStyle = "#26323f"; g.strokeRect(left, top, w, h);
  g.fillStyle = "#7b8a99";
  g.fillText(fmt(hi, Math.abs(hi) < 10 ? 2 : 0), 2, top + 8);
  g.fillText(fmt(lo, Math.abs(lo) < 10 ? 2 : 0), 2, top + h);
  g.fillText(`−${STRIP_SECONDS / SEC_PER_MIN} min`, left, H - 2);
  g.fillText("now", left + w - 20, H - 2);
  st.lines.forEach(([, col], i) => {
    g.strokeStyle = col; g.lineWidth = 1.5; g.beginPath();
    let pen = false;
    for (const [t, vals] of data) {
      const x = vals[k][i];
      if (x === null || !isFinite(x)) { pen = false; continue; }
      pen ? g.lineTo(px(t), py(x)) : g.moveTo(px(t), py(x));
      pen = true;
    }
    g.stroke();
  });
}

// ---- chart ----------------------------------------------------------------------------------
function addTrack(s, t) {
  const tr = view.track, L = view.hello.vessel.L_pp;
  const prev = tr[tr.length - 1];
  if (!prev || Math.hypot(s.x - prev[0], s.y - prev[1]) > L / 20 || t - prev[2] > 10) tr.push([s.x, s.y, t]);
  if (tr.length > TRACK_POINTS) tr.splice(0, tr.length - TRACK_POINTS);
}

// North-up (earth x up), y (starboard of the original course) to the right; fixed range
// (centre to the nearer edge) in nautical miles.
function chartFrame(canvas, s) {
  const ch = view.chart;
  const scale = Math.min(canvas.width, canvas.height) / 2 / (ch.range * view.u.m_per_nm);
  if (ch.follow || !ch.centre) ch.centre = [s.x, s.y];
  const [cx, cy] = ch.centre;
  return {
    scale,
    px: (x, y) => [canvas.width / 2 + (y - cy) * scale, canvas.height / 2 - (x - cx) * scale],
    earth: (a, b) => [cx - (b - canvas.height / 2) / scale, cy + (a - canvas.width / 2) / scale],
  };
}

function drawChart(m) {
  const c = $("chart"), g = c.getContext("2d"), s = m.state, f = chartFrame(c, s);
  g.clearRect(0, 0, c.width, c.height);
  drawRings(g, c, f);
  // past track with time ticks every minute (labels every 5 min, or 6-min ticks beyond 3 nm)
  const tickEvery = view.chart.range > 3 ? 360 : 60, labelEvery = view.chart.range > 3 ? 1800 : 300;
  g.strokeStyle = "#4fb3d9"; g.lineWidth = 1.5; g.beginPath();
  view.track.forEach(([x, y], i) => { const [a, b] = f.px(x, y); i ? g.lineTo(a, b) : g.moveTo(a, b); });
  const [sx, sy] = f.px(s.x, s.y);
  g.lineTo(sx, sy); g.stroke();
  g.fillStyle = "#4fb3d9"; g.font = "10px sans-serif";
  for (let i = 1; i < view.track.length; i++) {
    const [x0, y0, t0] = view.track[i - 1], [x1, y1, t1] = view.track[i];
    const k = Math.floor(t1 / tickEvery);
    if (k === Math.floor(t0 / tickEvery) || t1 <= t0) continue;
    const tt = k * tickEvery, w = (tt - t0) / (t1 - t0);
    const [a, b] = f.px(x0 + w * (x1 - x0), y0 + w * (y1 - y0));
    g.beginPath(); g.arc(a, b, 2.5, 0, 2 * Math.PI); g.fill();
    if (tt % labelEvery === 0) g.fillText(`${Math.round(tt / SEC_PER_MIN)}m`, a + 4, b - 3);
  }
  // COG/SOG vector: 6 minutes of travel over ground; heading line: to the chart's edge
  const nav = m.nav, cp = Math.cos(s.psi), sp = Math.sin(s.psi);
  const Lv = nav.sog * VECTOR_MIN * SEC_PER_MIN;
  const [vx, vy] = f.px(s.x + Lv * Math.cos(nav.cog), s.y + Lv * Math.sin(nav.cog));
  g.strokeStyle = "#9ad17a"; g.lineWidth = 2; g.beginPath(); g.moveTo(sx, sy); g.lineTo(vx, vy); g.stroke();
  g.beginPath(); g.arc(vx, vy, 3, 0, 2 * Math.PI); g.fillStyle = "#9ad17a"; g.fill();
  const Lh = view.chart.range * view.u.m_per_nm;
  const [hx, hy] = f.px(s.x + Lh * cp, s.y + Lh * sp);
  g.strokeStyle = "#e7a33e"; g.lineWidth = 1; g.setLineDash([6, 4]); g.beginPath();
  g.moveTo(sx, sy); g.lineTo(hx, hy); g.stroke(); g.setLineDash([]);
  // hull outline to scale (a symbol when smaller than 8 px)
  const hull = view.hello.hull;
  if (view.hello.vessel.L_pp * f.scale >= 8) {
    g.fillStyle = "#e8eef4"; g.strokeStyle = "#ffffff"; g.beginPath();
    hull.x.forEach((bx, i) => {
      const by = hull.y[i];
      const [a, b] = f.px(s.x + bx * cp - by * sp, s.y + bx * sp + by * cp);
      i ? g.lineTo(a, b) : g.moveTo(a, b);
    });
    g.closePath(); g.fill(); g.stroke();
  } else {
    g.strokeStyle = "#ffffff"; g.lineWidth = 1.5; g.beginPath(); g.arc(sx, sy, 5, 0, 2 * Math.PI); g.stroke();
  }
  for (const fn of HOOKS.chart) fn(g, f, m);
  drawScaleBar(g, c, f.scale);
}

function drawRings(g, c, f) {
  const R = view.chart.range * view.u.m_per_nm * f.scale;
  g.strokeStyle = "#1d3347"; g.lineWidth = 1;
  for (const k of [0.5, 1]) { g.beginPath(); g.arc(c.width / 2, c.height / 2, k * R, 0, 2 * Math.PI); g.stroke(); }
  g.fillStyle = "#7b8a99"; g.font = "12px sans-serif";
  g.fillText(`range ${view.chart.range} nm   rings ${view.chart.range / 2} nm   north up   ` +
             (view.chart.follow ? "following own ship" : "panned"), 10, 18);
}

function drawScaleBar(g, c, scale) {
  const nm = view.u.m_per_nm, want = view.chart.range / 3;
  const len = [0.05, 0.1, 0.2, 0.25, 0.5, 1, 2, 4, 5].filter((x) => x <= want).pop() || 0.05;
  const px = len * nm * scale, x0 = 14, y0 = c.height - 18;
  g.strokeStyle = "#d9e2ec"; g.fillStyle = "#d9e2ec"; g.lineWidth = 2;
  g.beginPath(); g.moveTo(x0, y0 - 5); g.lineTo(x0, y0); g.lineTo(x0 + px, y0); g.lineTo(x0 + px, y0 - 5); g.stroke();
  g.font = "12px sans-serif";
  g.fillText(`${len} nm (${fmt(len * nm, 0)} m)`, x0 + px + 8, y0);
}

function wireChart() {
  const sel = $("range");
  for (const r of RANGES_NM) sel.add(new Option(String(r), String(r), r === view.chart.range, r === view.chart.range));
  sel.addEventListener("change", () => { view.chart.range = Number(sel.value); });
  const follow = $("btn-follow");
  follow.addEventListener("click", () => { view.chart.follow = true; follow.classList.add("on"); });
  const c = $("chart");
  c.addEventListener("mousedown", (e) => { view.chart.drag = [e.offsetX, e.offsetY, ...(view.chart.centre || [0, 0])]; });
  window.addEventListener("mouseup", () => { view.chart.drag = null; });
  c.addEventListener("mousemove", (e) => {
    const d = view.chart.drag;
    if (!d || !view.last) return;
    const scale = Math.min(c.width, c.height) / 2 / (view.chart.range * view.u.m_per_nm);
    view.chart.follow = false; follow.classList.remove("on");
    view.chart.centre = [d[2] + (e.offsetY - d[1]) / scale, d[3] - (e.offsetX - d[0]) / scale];
    drawChart(view.last);
  });
  c.addEventListener("wheel", (e) => {
    e.preventDefault();
    const i = RANGES_NM.indexOf(view.chart.range) + (e.deltaY > 0 ? 1 : -1);
    view.chart.range = RANGES_NM[Math.max(0, Math.min(RANGES_NM.length - 1, i))];
    sel.value = String(view.chart.range);
  }, { passive: false });
}

function drawRudder(delta, order) {
  const c = $("rudder"), g = c.getContext("2d"), max = view.hello.vessel.max_rudder;
  const cx = c.width / 2, cy = 18, R = 120;
  g.clearRect(0, 0, c.width, c.height);
  // 0 rad points down (rudder seen from above, ship's bow up); starboard to the right
  const at = (a, r) => [cx + r * Math.sin(a), cy + r * Math.cos(a)];
  for (const [a0, a1, col] of [[-max, 0, "#e0524c"], [0, max, "#3fbf6f"]]) {
    g.strokeStyle = col; g.lineWidth = 8; g.beginPath();
    g.arc(cx, cy, R, Math.PI / 2 - a1, Math.PI / 2 - a0); g.stroke();
  }
  g.lineWidth = 1; g.strokeStyle = "#7b8a99"; g.fillStyle = "#7b8a99"; g.font = "11px sans-serif";
  g.textAlign = "center"; g.textBaseline = "middle";
  const every = max * view.u.deg_per_rad >= 25 ? 10 : 5;  // [deg] between dial labels
  for (let k = -30; k <= 30; k += every) {
    const a = k / view.u.deg_per_rad;
    if (Math.abs(a) > max + 1e-6) continue;
    const [a1, b1] = at(a, R - 6), [a2, b2] = at(a, R + 6), [a3, b3] = at(a, R + 18);
    g.beginPath(); g.moveTo(a1, b1); g.lineTo(a2, b2); g.stroke();
    g.fillText(String(Math.abs(k)), a3, b3);
  }
  g.textAlign = "start"; g.textBaseline = "alphabetic";
  const [ox, oy] = at(order, R - 12);  // order: a dot
  g.fillStyle = "#e7a33e"; g.beginPath(); g.arc(ox, oy, 6, 0, 2 * Math.PI); g.fill();
  const [nx, ny] = at(delta, R - 4);  // actual: the needle
  g.strokeStyle = "#ffffff"; g.lineWidth = 4; g.beginPath(); g.moveTo(cx, cy); g.lineTo(nx, ny); g.stroke();
}

// ---- header and instructor controls ---------------------------------------------------------
function wireControls() {
  $("btn-run").addEventListener("click", () =>
    send({ type: "run", action: view.last && view.last.clock.paused ? "start" : "pause" }));
  $("btn-pause-all").addEventListener("click", () =>
    send({ type: "run", action: view.last && view.last.clock.paused ? "start" : "pause" }));
  $("speedup").addEventListener("change", (e) => send({ type: "speedup", factor: Number(e.target.value) }));
  $("btn-record").addEventListener("click", () =>
    send({ type: "record", action: view.last && view.last.recording ? "stop" : "start" }));
  $("fault-rudder").addEventListener("click", () =>
    send({ type: "fault", kind: "rudder", active: !(view.last && view.last.faults.rudder) }));
  $("btn-reset").addEventListener("click", () => send({ type: "reset" }));
  $("btn-repo").addEventListener("click", () => {
    const d = ((Number($("repo-psi").value) % 360) + 360) % 360;
    send({ type: "reposition", x: Number($("repo-x").value), y: Number($("repo-y").value),
           heading: d / view.u.deg_per_rad });
  });
  $("imperial").addEventListener("change", () => { view.touched.clear(); });
}

function connect() {
  const q = INSTRUCTOR ? `?role=instructor&token=${encodeURIComponent(TOKEN)}` : "";
  const ws = new WebSocket(`${location.protocol === "https:" ? "wss" : "ws"}://${location.host}/ws${q}`);
  view.ws = ws;
  ws.onclose = () => { setStale(true); setTimeout(connect, 1000); };
  ws.onmessage = (ev) => {
    const m = JSON.parse(ev.data);
    if (m.type === "hello") onHello(m);
    else if (m.type === "state") { if (view.hello) onState(m); }
    else showReply(m);
  };
}

window.shipsimConsole = view;  // for tests and the browser's developer tools
wireControls();
wireChart();
setStale(true);
// Connect once every script of the page has run: instructor.js and replay.js register their
// hello hooks after this file, and a hello that arrived before them (the socket can open
// while the next script is still being fetched) would skip their panels.
if (document.readyState === "loading") document.addEventListener("DOMContentLoaded", connect);
else connect();

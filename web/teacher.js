// The lecturer's page: the join link and its QR code, the heat map and the live feed, polled
// once a second (the summary with If-None-Match), grades.csv, and a projector view.
import { request, download, el } from "./api.js";
import { MistakeColours, categoryOf, renderHeatMap, swatch } from "./heatmap.js";

const TOKEN_KEY = "rotlab.teacher";
const POLL_MS = 1000;
const FEED_LENGTH = 200;

const $ = (id) => document.getElementById(id);
const colours = new MistakeColours();
const state = { token: "", etag: "", summary: null, feedAfter: 0, feedNames: new Set(), ticks: 0, stopped: false };

/// The token from ?token=..., kept in sessionStorage; the address bar then shows /teacher only,
/// so the projected page never shows the token.
function takeToken() {
  const fromUrl = new URLSearchParams(location.search).get("token");
  if (fromUrl) {
    sessionStorage.setItem(TOKEN_KEY, fromUrl);
    history.replaceState(null, "", location.pathname);
    return fromUrl;
  }
  return sessionStorage.getItem(TOKEN_KEY) || "";
}

function setStatus(text) { $("status").textContent = text || ""; }

function stop(text) {
  state.stopped = true;
  setStatus(text);
}

/// Refusals that polling cannot cure; null for the ones worth retrying.
function fatal(reply) {
  if (reply.status === 401) return "This teacher link is not valid for the running server: open the teacher: line that rotlab serve printed.";
  if (reply.status === 403) return "This is a student's token: the lecturer's page needs the teacher: line that rotlab serve printed.";
  return null;
}

function drawQr(url) {
  const canvas = $("qr");
  if (typeof window.qrcode !== "function") { canvas.hidden = true; return; }
  const code = window.qrcode(0, "M");
  code.addData(url);
  code.make();
  const modules = code.getModuleCount();
  const quiet = 4;
  const scale = Math.max(1, Math.floor(canvas.width / (modules + 2 * quiet)));
  canvas.width = canvas.height = (modules + 2 * quiet) * scale;
  const g = canvas.getContext("2d");
  g.fillStyle = "#fff";
  g.fillRect(0, 0, canvas.width, canvas.height);
  g.fillStyle = "#000";
  for (let r = 0; r < modules; ++r)
    for (let c = 0; c < modules; ++c)
      if (code.isDark(r, c)) g.fillRect((c + quiet) * scale, (r + quiet) * scale, scale, scale);
}

async function loadInfo() {
  const reply = await request("/api/teacher/info", { token: state.token });
  const refusal = fatal(reply);
  if (refusal) { stop(refusal); return false; }
  if (!reply.ok || !reply.body) { setStatus(`Waiting for the server: ${reply.errorText}.`); return false; }
  const info = reply.body;
  if (info.title) { $("title").textContent = info.title; document.title = `${info.title}: the class live`; }
  $("join-url").textContent = info.student_url;
  drawQr(info.student_url);
  showCounts(info.students, info.answers);
  return true;
}

function showCounts(students, answers) {
  $("counts").textContent = `${students} ${students === 1 ? "student" : "students"} joined, ${answers} ${answers === 1 ? "answer" : "answers"} checked`;
}

function showAnswers() {
  return !document.documentElement.classList.contains("projector") || $("show-answers").checked;
}

function redraw() {
  if (!state.summary) return;
  renderHeatMap($("heat"), $("legend"), state.summary, state.feedNames, colours, showAnswers());
}

async function pollSummary() {
  const headers = state.etag ? { "If-None-Match": state.etag } : {};
  const reply = await request("/api/teacher/summary", { token: state.token, headers });
  const refusal = fatal(reply);
  if (refusal) { stop(refusal); return; }
  if (reply.status === 304) return;
  if (!reply.ok || !reply.body) { setStatus(`Connection lost (${reply.errorText}); trying again every second…`); return; }
  setStatus("");
  state.etag = reply.headers.get("ETag") || "";
  state.summary = reply.body;
  redraw();
}

function feedItem(a) {
  const li = el("li");
  li.dataset.seq = a.seq;
  const time = a.time ? new Date(a.time).toLocaleTimeString([], { hour: "2-digit", minute: "2-digit", second: "2-digit" }) : "";
  const category = categoryOf(a, colours);
  const what = el("span", "what");
  what.append(el("span", "name", a.student), document.createTextNode(` · ${a.exercise} · attempt ${a.attempt}: ${category.label} `));
  what.append(el("span", "said private", `“${a.answer}”`));
  li.append(el("span", "time", time), swatch(category), what);
  return li;
}

async function pollFeed() {
  const reply = await request(`/api/teacher/answers?after=${state.feedAfter}`, { token: state.token });
  const refusal = fatal(reply);
  if (refusal) { stop(refusal); return; }
  if (!reply.ok || !reply.body || !Array.isArray(reply.body.answers)) return;
  const feed = $("feed");
  let newNames = false;
  const answers = reply.body.answers;
  for (const a of answers) {
    if (!state.feedNames.has(a.student)) { state.feedNames.add(a.student); newNames = true; }
    state.feedAfter = Math.max(state.feedAfter, Number(a.seq) || 0);
  }
  for (const a of answers.slice(-FEED_LENGTH)) feed.prepend(feedItem(a));
  if (typeof reply.body.last === "number") state.feedAfter = Math.max(state.feedAfter, reply.body.last);
  while (feed.children.length > FEED_LENGTH) feed.lastElementChild.remove();
  if (!feed.children.length) feed.append(el("li", "empty", "No answer yet."));
  else if (answers.length) feed.querySelectorAll("li.empty").forEach((e) => e.remove());
  if (answers.length) await refreshCounts();
  if (newNames) redraw();
}

async function refreshCounts() {
  const reply = await request("/api/teacher/info", { token: state.token });
  if (reply.ok && reply.body) showCounts(reply.body.students, reply.body.answers);
}

async function poll() {
  if (state.stopped) return;
  // the counts also change by joins alone: every fifth second without new answers
  const tasks = [pollSummary(), pollFeed()];
  if (++state.ticks % 5 === 0) tasks.push(refreshCounts());
  await Promise.all(tasks);
  if (!state.stopped) setTimeout(poll, POLL_MS);
}

function toggleProjector() {
  const on = document.documentElement.classList.toggle("projector");
  $("projector").setAttribute("aria-pressed", String(on));
  $("projector").textContent = on ? "Normal view" : "Projector view";
  redraw();
}

function toggleJoinPanel() {
  const panel = $("join-panel");
  panel.hidden = !panel.hidden;
  $("join-toggle").textContent = panel.hidden ? "Show join link" : "Hide join link";
}

async function saveCsv() {
  const reply = await download("/api/teacher/grades.csv", state.token, "grades.csv");
  setStatus(reply.ok ? "" : `grades.csv could not be fetched: ${reply.errorText}.`);
}

async function start() {
  state.token = takeToken();
  $("projector").addEventListener("click", toggleProjector);
  $("join-toggle").addEventListener("click", toggleJoinPanel);
  $("show-answers").addEventListener("change", () => {
    document.documentElement.classList.toggle("show-answers", $("show-answers").checked);
    redraw();
  });
  $("csv").addEventListener("click", saveCsv);
  if (!state.token) {
    stop("This page needs the teacher link that rotlab serve printed (…/teacher?token=…).");
    return;
  }
  while (!(await loadInfo())) {
    if (state.stopped) return;
    await new Promise((resolve) => setTimeout(resolve, POLL_MS));
  }
  poll();
}

start();

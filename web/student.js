// The student page: join with a name, the sheet, one Check per exercise, the verdict and the
// diagnosis. The token lives in localStorage so a reload keeps the student joined.
import { request, pointsText, el } from "./api.js";
import { appendFormula, formulaBlock, matrixTable, mathText } from "./formula.js";

const STORAGE_KEY = "rotlab.student";
const MAX_NAME_CHARS = 64;

const $ = (id) => document.getElementById(id);
const cards = new Map();  // exercise id -> {card, input, button, verdict, points}

function saved() {
  try { return JSON.parse(localStorage.getItem(STORAGE_KEY)); } catch (err) { return null; }
}

function setStatus(text) { $("status").textContent = text || ""; }

function showJoin(message) {
  localStorage.removeItem(STORAGE_KEY);
  $("sheet").hidden = true;
  $("who").hidden = true;
  $("join").hidden = false;
  $("join-error").textContent = message || "";
  setStatus("");
  $("name").focus();
}

/// The client's own check, so an obviously bad name gets its message without a round trip.
function nameProblem(name) {
  const chars = [...name].length;
  if (name.trim() === "") return "Type your name first.";
  if (chars > MAX_NAME_CHARS) return `That name is ${chars} characters long: at most ${MAX_NAME_CHARS}, please.`;
  return "";
}

async function join(event) {
  event.preventDefault();
  const name = $("name").value.trim();
  const problem = nameProblem(name);
  if (problem) { $("join-error").textContent = problem; return; }
  const button = $("join").querySelector("button");
  button.disabled = true;
  const reply = await request("/api/join", { method: "POST", json: { name } });
  button.disabled = false;
  if (reply.status === 201 && reply.body && reply.body.token) {
    localStorage.setItem(STORAGE_KEY, JSON.stringify({ student: reply.body.student, token: reply.body.token, name }));
    await openSheet();
    return;
  }
  const messages = {
    409: `The name “${name}” is taken in this class: add an initial or a number.`,
    400: `That name cannot be used (${reply.errorText}): 1 to ${MAX_NAME_CHARS} characters of text.`,
    429: "Too many tries at once: wait a second and join again.",
  };
  $("join-error").textContent = messages[reply.status] || `Could not join: ${reply.errorText}.`;
}

function exerciseCard(exercise, number) {
  const card = el("li", "card exercise");
  card.dataset.exercise = exercise.id;
  const head = el("div", "head");
  const title = el("h2", "", `${number}. `);
  appendFormula(title, exercise.title || `Exercise ${exercise.id}`);
  const points = el("span", "points", pointsText(exercise.points));
  head.append(title, points);
  card.append(head, formulaBlock(exercise.statement));
  if (Array.isArray(exercise.matrix) && exercise.matrix.length) card.append(matrixTable(exercise.matrix));
  if (exercise.answer_format) {
    const format = el("p", "format", "Answer: ");
    appendFormula(format, exercise.answer_format);
    card.append(format);
  }
  const form = el("form", "answer");
  const input = el("input");
  input.type = "text";
  input.autocomplete = "off";
  input.spellcheck = false;
  input.setAttribute("autocapitalize", "off");
  input.setAttribute("aria-label", `Answer to exercise ${number}`);
  input.placeholder = "your answer";
  const button = el("button", "", "Check");
  button.type = "submit";
  form.append(input, button);
  const verdict = el("div", "verdict");
  verdict.setAttribute("aria-live", "polite");
  card.append(form, verdict);
  const entry = { card, input, button, verdict, points: Number(exercise.points) };
  form.addEventListener("submit", (event) => { event.preventDefault(); check(exercise.id, entry); });
  cards.set(exercise.id, entry);
  return card;
}

function line(className, label, text) {
  const p = el("p", className);
  if (label) p.append(el("strong", "", label));
  appendFormula(p, text);
  return p;
}

/// Shows one graded attempt (the POST /api/answers reply, or an entry of GET /api/answers).
function showVerdict(entry, result, earlier) {
  const v = entry.verdict;
  v.replaceChildren();
  const attempt = result.attempt ? ` · attempt ${result.attempt}` : "";
  const when = earlier && result.time ? ` · ${new Date(result.time).toLocaleTimeString()}` : "";
  if (result.correct) {
    v.className = "verdict ok";
    v.append(el("p", "word", `✓ Correct: ${+Number(result.points).toFixed(2)} of ${+entry.points.toFixed(2)}${attempt}${when}`));
    for (const note of Array.isArray(result.notes) ? result.notes : []) v.append(line("note", "", note));
    return;
  }
  if (result.verdict === "unreadable") {
    v.className = "verdict unreadable";
    v.append(el("p", "word", `? Unreadable${attempt}${when}`), line("", "", result.error_text || ""));
    return;
  }
  v.className = "verdict bad";
  v.append(el("p", "word", `✗ Wrong${attempt}${when}`));
  if (result.mistake_title) v.append(line("mistake", "", result.mistake_title));
  if (result.explanation) v.append(line("", "", result.explanation));
  if (result.equation) v.append(line("equation", "Lecture: ", result.equation));
  if (result.error_text) v.append(line("off-by", "", result.error_text));
  if (result.hint) v.append(line("hint", "Hint: ", result.hint));
}

function showProblem(entry, text) {
  entry.verdict.className = "verdict unreadable";
  entry.verdict.replaceChildren(line("", "", text));
}

async function check(exerciseId, entry) {
  const answer = entry.input.value.trim();
  if (answer === "") { showProblem(entry, "Type an answer first, e.g. numbers separated by commas."); return; }
  const me = saved();
  if (!me) { showJoin("Join again: this browser forgot who you are."); return; }
  entry.button.disabled = true;
  entry.verdict.classList.add("pending");
  const reply = await request("/api/answers", { method: "POST", token: me.token, json: { exercise: exerciseId, answer } });
  entry.button.disabled = false;
  entry.verdict.classList.remove("pending");
  if (reply.status === 200 && reply.body) { showVerdict(entry, reply.body, false); return; }
  if (reply.status === 401) { showJoin("The server does not know you any more (it was restarted with a new class): join again."); return; }
  const messages = {
    422: `Could not read your answer: ${reply.errorText}`,
    429: "Too many answers at once: wait a second, then check again.",
    404: "This exercise is no longer on the sheet: reload the page.",
  };
  showProblem(entry, messages[reply.status] || `Not checked: ${reply.errorText}.`);
}

async function openSheet() {
  const me = saved();
  if (!me) { showJoin(); return; }
  setStatus("Loading the sheet…");
  const reply = await request("/api/exercises", { token: me.token });
  if (reply.status === 401) { showJoin("Your earlier session is unknown to this server: join again."); return; }
  if (!reply.ok || !reply.body) { setStatus(`Cannot load the sheet: ${reply.errorText}.`); return; }
  $("join").hidden = true;
  $("who").hidden = false;
  $("who-name").textContent = me.name || `student ${me.student}`;
  if (reply.body.title) {
    $("title").replaceChildren();
    appendFormula($("title"), reply.body.title);
    document.title = mathText(reply.body.title);
  }
  const list = $("exercises");
  list.replaceChildren();
  cards.clear();
  (reply.body.exercises || []).forEach((exercise, i) => list.append(exerciseCard(exercise, i + 1)));
  $("sheet").hidden = false;
  setStatus("");
  await showEarlierAnswers(me);
}

/// After a reload: the last attempt of each exercise, with its answer back in the field.
async function showEarlierAnswers(me) {
  const reply = await request("/api/answers", { token: me.token });
  if (!reply.ok || !reply.body || !Array.isArray(reply.body.answers)) return;
  const last = new Map();
  for (const a of reply.body.answers) last.set(a.exercise, a);
  for (const [id, a] of last) {
    const entry = cards.get(id);
    if (!entry) continue;
    entry.input.value = a.answer || "";
    showVerdict(entry, a, true);
  }
}

$("join").addEventListener("submit", join);
// Leaving forgets the token on this device; the name stays taken (it holds the answers), so ask.
$("leave").addEventListener("click", () => {
  if (!window.confirm("Leave? Your answers stay with the lecturer, but you cannot join again under the same name.")) return;
  showJoin("You left this device; your answers stay with the lecturer.");
});
openSheet();

// The lecturer's heat map: students x exercises, each cell coloured by the diagnosis of the
// student's best attempt (the summary's answers), with a legend that names the mistakes.
import { el } from "./api.js";
import { appendFormula } from "./formula.js";

const PALETTE_SIZE = 10;  // .c-m0 ... .c-m9 in style.css
const LETTERS = "ABCDEFGHJKLMNPQRSTUVWXYZ";

const FIXED = {
  correct: { key: "correct", css: "c-correct", mark: "✓", label: "correct" },
  wrong: { key: "wrong", css: "c-wrong", mark: "✗", label: "wrong (no known mistake)" },
  unreadable: { key: "unreadable", css: "c-unreadable", mark: "?", label: "unreadable answer" },
  none: { key: "none", css: "c-none", mark: "", label: "not answered" },
};

/// Keeps the colour and letter of every mistake stable while the class answers, with its title
/// and the lecture's equation once the summary has named them.
export class MistakeColours {
  constructor() { this.order = new Map(); }
  category(mistakeId, title, equation) {
    if (!this.order.has(mistakeId)) this.order.set(mistakeId, { index: this.order.size, title: "", equation: "" });
    const m = this.order.get(mistakeId);
    if (title) m.title = title;
    if (equation) m.equation = equation;
    return { key: mistakeId, css: `c-m${m.index % PALETTE_SIZE}`, mark: LETTERS[m.index % LETTERS.length],
             label: m.title || mistakeId.replace(/-/g, " "), equation: m.equation };
  }
}

/// The category of one graded answer (or of no answer), for the heat map and the live feed.
export function categoryOf(answer, colours) {
  if (!answer) return FIXED.none;
  if (answer.correct) return FIXED.correct;
  if (answer.verdict === "unreadable") return FIXED.unreadable;
  if (answer.mistake) return colours.category(answer.mistake, answer.mistake_title);
  return FIXED.wrong;
}

export function swatch(category) {
  const s = el("span", `swatch ${category.css}`, category.mark);
  s.setAttribute("aria-hidden", "true");
  return s;
}

/// Renders the table into `table` and the legend into `legend`. `extraNames`: students known
/// from the live feed but not (yet) in the summary. `showAnswers`: answer texts in tooltips.
export function renderHeatMap(table, legend, summary, extraNames, colours, showAnswers) {
  const exercises = summary.exercises || [];
  const rows = new Map();
  for (const s of summary.students || []) rows.set(String(s.student), s.answers || []);
  for (const name of extraNames) if (!rows.has(name)) rows.set(name, []);
  // Mistake titles first from the per-exercise lists, so letters follow the sheet's order.
  for (const e of exercises) for (const m of e.mistakes || []) colours.category(m.mistake, m.title, m.equation);
  for (const m of summary.common_mistakes || []) colours.category(m.mistake, m.title, m.equation);

  const counts = new Map();
  const head = el("thead");
  const headRow = head.insertRow();
  headRow.append(el("th", "", "student"));
  exercises.forEach((e, i) => {
    const th = el("th");
    th.append(el("span", "", `${i + 1} ${e.id}`));
    th.title = e.id;
    headRow.append(th);
  });
  const body = el("tbody");
  const names = [...rows.keys()].sort((a, b) => a.localeCompare(b));
  for (const name of names) {
    const byExercise = new Map(rows.get(name).map((a) => [a.exercise, a]));
    const tr = body.insertRow();
    const th = el("th", "", name);
    th.scope = "row";
    th.title = name;
    tr.append(th);
    for (const e of exercises) {
      const answer = byExercise.get(e.id);
      const category = categoryOf(answer, colours);
      counts.set(category.key, (counts.get(category.key) || 0) + 1);
      const td = el("td", category.css, category.mark);
      td.dataset.student = name;
      td.dataset.exercise = e.id;
      td.dataset.category = category.key;
      td.title = `${name}, ${e.id}: ${category.label}` + (showAnswers && answer ? ` (“${answer.answer}”)` : "");
      tr.append(td);
    }
  }
  table.replaceChildren(head, body);
  if (!names.length) {
    const tr = body.insertRow();
    const td = el("td", "empty", "Nobody has answered yet: students join with the link above.");
    td.colSpan = exercises.length + 1;
    tr.append(td);
  }

  // The legend: correct, the mistakes of the best attempts by count (the class's common
  // mistakes, with the lecture's equation), then wrong without diagnosis, unreadable, none.
  const mistakes = [...colours.order.keys()].map((id) => colours.category(id))
    .filter((c) => counts.get(c.key)).sort((a, b) => counts.get(b.key) - counts.get(a.key));
  const items = [FIXED.correct, ...mistakes, FIXED.wrong, FIXED.unreadable, FIXED.none];
  legend.replaceChildren(...items.map((c) => {
    const li = el("li");
    const label = el("span");
    appendFormula(label, c.label);
    label.append(" ", el("span", "count", `× ${counts.get(c.key) || 0}`));
    if (c.equation) appendFormula(label.appendChild(el("span", "eq")), ` ${c.equation}`);
    li.append(swatch(c), label);
    return li;
  }));
}

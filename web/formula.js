// Plain-text mathematics of the exercise engine as DOM nodes (never HTML strings).
// The statements are Unicode already (α, φ = 80°, (1, 1, 1)/√3, q⁻¹, q₀); what remains is
// written ASCII-style and is typeset here:
//   R_z(α), q_s, s_x        -> subscript after a letter: R<sub>z</sub>(α)
//   R11 ... R33             -> matrix entries: R<sub>11</sub>
//   M^T, x^2, q^-1          -> superscript
//   80 deg, sqrt(3), pi     -> 80°, √3, π (titles are written by lecturers in ASCII)
// Lines drawn as a matrix with ⎡ ⎢ ⎣ ... ⎤ ⎥ ⎦ become a table (class "matrix").

const WORDS = [
  [/(\d)\s*(?:deg|degrees)\b/g, "$1°"],
  [/\bsqrt\s*\(\s*([0-9.]+)\s*\)/g, "√$1"],
  [/\bsqrt\b/g, "√"],
  [/\b(alpha|beta|gamma|phi|theta|psi|omega)\b/g, (m) => GREEK[m]],
  [/\bpi\b/g, "π"],
];
const GREEK = { alpha: "α", beta: "β", gamma: "γ", phi: "φ", theta: "θ", psi: "ψ", omega: "ω" };

// One token: a subscript X_abc (after a letter), R11-style entry, or a superscript ^T / ^-1 / ^2.
const SCRIPT = /([A-Za-zα-ωΑ-Ω])_([A-Za-z0-9]+)|\b(R)([1-3][1-3])\b|\^(\(?-?[A-Za-z0-9]+\)?)/g;

/// Text with the ASCII spellings replaced by their symbols (a string, for titles and tooltips).
export function mathText(text) {
  let s = String(text);
  for (const [pattern, replacement] of WORDS) s = s.replace(pattern, replacement);
  return s;
}

/// Appends the typeset form of one line of text to `parent` (text nodes, <sub>, <sup>).
export function appendFormula(parent, text) {
  const s = mathText(text);
  let last = 0;
  for (const m of s.matchAll(SCRIPT)) {
    const before = m[1] !== undefined ? s.slice(last, m.index) + m[1] : s.slice(last, m.index) + (m[3] || "");
    parent.append(document.createTextNode(before));
    const script = document.createElement(m[5] !== undefined ? "sup" : "sub");
    script.textContent = m[2] ?? m[4] ?? m[5].replace(/^\((.*)\)$/, "$1");
    parent.append(script);
    last = m.index + m[0].length;
  }
  parent.append(document.createTextNode(s.slice(last)));
  return parent;
}

/// A matrix (rows of entry strings) as <table class="matrix">.
export function matrixTable(rows) {
  const table = document.createElement("table");
  table.className = "matrix";
  const body = table.createTBody();
  for (const row of rows) {
    const tr = body.insertRow();
    for (const entry of row) tr.insertCell().textContent = String(entry).replace(/-/g, "−");
  }
  return table;
}

const MATRIX_LINE = /^\s*[⎡⎢⎣\[]\s*(.*?)\s*[⎤⎥⎦\]]\s*$/;

/// A whole statement: paragraphs per line, matrix drawings as tables. Returns a <div>.
export function formulaBlock(text, className = "statement") {
  const div = document.createElement("div");
  div.className = className;
  const lines = String(text).split("\n");
  for (let i = 0; i < lines.length; ++i) {
    const rows = [];
    while (i < lines.length && MATRIX_LINE.test(lines[i]) && /[⎡⎢⎣]/.test(lines[i])) {
      rows.push(lines[i].match(MATRIX_LINE)[1].split(/\s+/));
      ++i;
    }
    if (rows.length) {
      div.append(matrixTable(rows));
      --i;
      continue;
    }
    if (lines[i].trim() === "") continue;
    div.append(appendFormula(document.createElement("p"), lines[i]));
  }
  return div;
}

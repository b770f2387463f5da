// The one way both pages talk to `rotlab serve`: JSON over fetch with a bearer token.

/// The reply of one request: HTTP status, parsed JSON body (or null), and the response headers.
export class Reply {
  constructor(status, body, headers) {
    this.status = status;
    this.body = body;
    this.headers = headers;
  }
  get ok() { return this.status >= 200 && this.status < 300; }
  /// The server's {"error": "..."} text, or a sentence naming the status.
  get errorText() {
    if (this.body && typeof this.body.error === "string") return this.body.error;
    if (this.status === 0) return "the server cannot be reached (is rotlab serve still running?)";
    return `the server answered ${this.status}`;
  }
}

/// Sends one request. `options`: {method, token, json, headers}. Never throws: a network failure
/// is a Reply with status 0.
export async function request(path, options = {}) {
  const headers = Object.assign({}, options.headers || {});
  if (options.token) headers["Authorization"] = "Bearer " + options.token;
  const init = { method: options.method || "GET", headers, cache: "no-store" };
  if (options.json !== undefined) {
    headers["Content-Type"] = "application/json";
    init.body = JSON.stringify(options.json);
  }
  let response;
  try {
    response = await fetch(path, init);
  } catch (err) {
    return new Reply(0, null, new Headers());
  }
  let body = null;
  const type = response.headers.get("Content-Type") || "";
  if (response.status !== 304 && type.includes("json")) {
    try { body = await response.json(); } catch (err) { body = null; }
  }
  return new Reply(response.status, body, response.headers);
}

/// Downloads a protected file (e.g. grades.csv): fetch with the bearer header, save as a blob.
export async function download(path, token, filename) {
  let response;
  try {
    response = await fetch(path, { headers: { Authorization: "Bearer " + token }, cache: "no-store" });
  } catch (err) {
    return new Reply(0, null, new Headers());
  }
  if (!response.ok) {
    let body = null;
    try { body = await response.json(); } catch (err) { body = null; }
    return new Reply(response.status, body, response.headers);
  }
  const url = URL.createObjectURL(await response.blob());
  const link = document.createElement("a");
  link.href = url;
  link.download = filename;
  document.body.append(link);
  link.click();
  link.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10000);
  return new Reply(response.status, null, response.headers);
}

/// "2 points", "1 point", "0.5 points".
export function pointsText(points) {
  const n = Number(points);
  return `${+n.toFixed(2)} ${n === 1 ? "point" : "points"}`;
}

/// A new element with a class and text (textContent: data never becomes markup).
export function el(tag, className, text) {
  const e = document.createElement(tag);
  if (className) e.className = className;
  if (text !== undefined && text !== null) e.textContent = String(text);
  return e;
}

// The page's one door to the server: JSON in, JSON out, the server's one-line error message
// thrown as an ApiError (the contract: /tmp/lab-api.md, the README's "The lab" section).

export class ApiError extends Error {}

/** GET (body undefined) or POST JSON to `path`; resolves to the parsed reply. */
export async function api(path, body, { signal } = {}) {
  const init = body === undefined
    ? { signal }
    : { method: 'POST', headers: { 'content-type': 'application/json' }, body: JSON.stringify(body), signal };
  const r = await fetch(path, init);
  const text = await r.text();
  let json;
  try {
    json = JSON.parse(text);
  } catch {
    throw new ApiError(`${path}: HTTP ${r.status}: ${text.slice(0, 200)}`);
  }
  if (!r.ok) throw new ApiError(json.error ?? `${path}: HTTP ${r.status}`);
  return json;
}

/**
 * POST JSON to `path` and read an application/x-ndjson reply line by line, calling
 * `onLine(object)` for each. Aborting `signal` closes the connection (the server then
 * cancels the work).
 */
export async function apiStream(path, body, onLine, { signal } = {}) {
  const r = await fetch(path, { method: 'POST', headers: { 'content-type': 'application/json' }, body: JSON.stringify(body), signal });
  if (!r.ok) {
    const text = await r.text();
    let msg = `${path}: HTTP ${r.status}`;
    try { msg = JSON.parse(text).error ?? msg; } catch { /* not JSON */ }
    throw new ApiError(msg);
  }
  const reader = r.body.getReader();
  const dec = new TextDecoder();
  let buf = '';
  for (;;) {
    const { value, done } = await reader.read();
    if (done) break;
    buf += dec.decode(value, { stream: true });
    let nl;
    while ((nl = buf.indexOf('\n')) >= 0) {
      const line = buf.slice(0, nl).trim();
      buf = buf.slice(nl + 1);
      if (line) onLine(JSON.parse(line));
    }
  }
  if (buf.trim()) onLine(JSON.parse(buf));
}

/** A number as text: 10 significant digits, trailing zeros dropped (100, 0.1234567891, 1.5e-7). */
export function fmt(x, digits = 10) {
  if (x === null || x === undefined) return '–';
  if (typeof x !== 'number') return String(x);
  if (!Number.isFinite(x)) return String(x);
  return String(Number(x.toPrecision(digits)));
}

/** Short display: 4 significant digits; below 10⁻³ in magnitude as 8.085e-6. */
export const fmt4 = (x) => (typeof x === 'number' && x !== 0 && Math.abs(x) < 1e-3 ? x.toExponential(3).replace(/\.?0+e/, 'e') : fmt(x, 4));

/** `f` called at most once per `ms`, with the last arguments (trailing edge). */
export function debounce(f, ms) {
  let t = null;
  return (...args) => {
    clearTimeout(t);
    t = setTimeout(() => f(...args), ms);
  };
}

export const $ = (id) => document.getElementById(id);

export function el(tag, attrs = {}, ...children) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (k === 'onclick') e.addEventListener('click', v);
    else e.setAttribute(k, v);
  }
  for (const c of children) e.append(c instanceof Node ? c : document.createTextNode(String(c)));
  return e;
}

/** An HTML table from a header row and rows of cells. */
export function table(headers, rows, attrs = {}) {
  return el('table', { class: 'grid', ...attrs },
    el('tr', {}, ...headers.map((h) => el('th', {}, h))),
    ...rows.map((r) => el('tr', {}, ...r.map((c) => el('td', {}, c)))));
}

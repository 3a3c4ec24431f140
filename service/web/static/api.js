// The page's one door to the server: /v1 calls with the tab's token, server-sent events over fetch
// (EventSource cannot send a token), uploads with progress, downloads. Same origin only.

const KEY = "sparis.token";

export const token = {
  // sessionStorage: the token lives until the tab closes, never on disk past it
  get: () => sessionStorage.getItem(KEY),
  set: (value) => sessionStorage.setItem(KEY, value),
  clear: () => sessionStorage.removeItem(KEY),
};

export class ApiError extends Error {
  constructor(status, problem) {
    super(problem.detail || problem.title || `HTTP ${status}`);
    this.status = status;
    this.code = problem.code || (status === 0 ? "network" : "http_" + status);
    this.field = problem.field || null;
    this.file = problem.file || null;
  }
}

let authNeeded = () => {};
export function onAuthNeeded(handler) {
  authNeeded = handler;
}

function headers(extra = {}) {
  const h = { ...extra };
  const t = token.get();
  if (t) h.Authorization = `Bearer ${t}`;
  return h;
}

async function problem(response) {
  try {
    return await response.json();
  } catch {
    return {};
  }
}

export async function api(path, { method = "GET", json, body, signal, raw = false } = {}) {
  const extra = json !== undefined ? { "Content-Type": "application/json" } : {};
  let response;
  try {
    response = await fetch(path, {
      method,
      headers: headers(extra),
      body: json !== undefined ? JSON.stringify(json) : body,
      signal,
    });
  } catch (err) {
    if (err.name === "AbortError") throw err;
    throw new ApiError(0, { detail: `cannot reach the server (${err.message})` });
  }
  if (!response.ok) {
    const p = await problem(response);
    if (response.status === 401) authNeeded(p);
    throw new ApiError(response.status, p);
  }
  if (raw) return response;
  if (response.status === 204) return null;
  return (response.headers.get("content-type") || "").includes("json") ? response.json() : response;
}

// Server-sent events read with fetch: onEvent(name, data, id). Reconnects after a dropped connection
// with Last-Event-ID, until the server ends the stream and done() says so, or signal aborts.
export async function stream(path, onEvent, { signal, done = () => false } = {}) {
  let last = null;
  let wait = 500;
  while (!signal?.aborted) {
    try {
      const h = headers({ Accept: "text/event-stream" });
      if (last !== null) h["Last-Event-ID"] = last;
      const response = await fetch(path, { headers: h, signal });
      if (!response.ok) {
        const p = await problem(response);
        if (response.status === 401) authNeeded(p);
        if (response.status < 500) return; // gone, forbidden: reconnecting will not help
        throw new Error(`HTTP ${response.status}`);
      }
      wait = 500;
      const reader = response.body.pipeThrough(new TextDecoderStream()).getReader();
      let buffer = "";
      for (;;) {
        const { value, done: ended } = await reader.read();
        if (ended) break;
        buffer += value;
        let cut;
        while ((cut = buffer.indexOf("\n\n")) >= 0) {
          const block = buffer.slice(0, cut);
          buffer = buffer.slice(cut + 2);
          let name = "message",
            data = "",
            id = null;
          for (const line of block.split("\n")) {
            if (line.startsWith("event:")) name = line.slice(6).trim();
            else if (line.startsWith("data:")) data += line.slice(5).trim();
            else if (line.startsWith("id:")) id = line.slice(3).trim();
          }
          if (id !== null) last = id;
          if (data) onEvent(name, JSON.parse(data), id);
        }
      }
      if (done()) return;
    } catch (err) {
      if (signal?.aborted) return;
    }
    await new Promise((r) => setTimeout(r, wait));
    wait = Math.min(wait * 2, 10000);
  }
}

// PUT a file with upload progress (fetch reports none): resolves the JSON answer, rejects ApiError.
export function put(path, blob, onProgress, signal) {
  return new Promise((resolve, reject) => {
    const xhr = new XMLHttpRequest();
    xhr.open("PUT", path);
    for (const [k, v] of Object.entries(headers({ "Content-Type": "application/octet-stream" })))
      xhr.setRequestHeader(k, v);
    xhr.upload.onprogress = (e) => onProgress && onProgress(e.loaded);
    xhr.onload = () => {
      let body = {};
      try {
        body = JSON.parse(xhr.responseText || "{}");
      } catch {}
      if (xhr.status >= 200 && xhr.status < 300) resolve(body);
      else {
        if (xhr.status === 401) authNeeded(body);
        reject(new ApiError(xhr.status, body));
      }
    };
    xhr.onerror = () => reject(new ApiError(0, { detail: "the connection dropped" }));
    xhr.onabort = () => reject(new DOMException("aborted", "AbortError"));
    signal?.addEventListener("abort", () => xhr.abort());
    xhr.send(blob);
  });
}

// Fetch with the token and save what comes as a file.
export async function download(path, filename) {
  const response = await api(path, { raw: true });
  const url = URL.createObjectURL(await response.blob());
  const a = Object.assign(document.createElement("a"), { href: url, download: filename });
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10000);
}

// An image behind the token, as an object URL.
export async function blobUrl(path, signal) {
  const response = await api(path, { raw: true, signal });
  return URL.createObjectURL(await response.blob());
}

// The Sparis page: #/ (jobs), #/submit, #/jobs/ID. Everything comes from the /v1 API (docs/web.md).
import { api, stream, download, blobUrl, token, onAuthNeeded, ApiError } from "./api.js";
import { lineChart, legend } from "./charts.js";
// the 3D view (and three.js, most of the page's bytes) loads with the first job page, not before
const viewer3d = () => import("./viewer3d.js");
let SceneView, rampColour, certaintyColour;
import { fromDrop, fromInput, unpack, uploadAll, stripRoot, ARCHIVE } from "./upload.js";

// the statuses of the API's Job schema, in the order a job meets them
const STATUSES = ["uploading", "queued", "running", "succeeded", "failed", "canceled"];
const ACTIVE = ["uploading", "queued", "running"];
const PAGE = 50;
const main = document.querySelector("main");
let cleanup = () => {};
let info = null;
let optionList = null;

const esc = (s) => String(s ?? "").replace(/[&<>"']/g, (c) => `&#${c.charCodeAt(0)};`);
const h = (html) => Object.assign(document.createElement("template"), { innerHTML: html.trim() }).content.firstChild;

function duration(s) {
  if (s === null || s === undefined) return "";
  s = Math.max(0, Math.round(s));
  if (s < 60) return `${s} s`;
  if (s < 3600) return `${Math.floor(s / 60)} min ${s % 60} s`;
  if (s < 86400) return `${Math.floor(s / 3600)} h ${Math.floor((s % 3600) / 60)} min`;
  return `${Math.floor(s / 86400)} d ${Math.floor((s % 86400) / 3600)} h`;
}
const age = (t) => duration(Date.now() / 1000 - t);
const pct = (x) => `${Math.round((x || 0) * 100)} %`;
const width = (x) => `${(Math.min(Math.max(x || 0, 0), 1) * 100).toFixed(1)}%`; // a CSS length
const num = (x, d = 3) => (x === null || x === undefined ? "" : Number(x).toFixed(d));

function problemBox(err) {
  const where = [err.file && `file <code>${esc(err.file)}</code>`, err.field && `field <code>${esc(err.field)}</code>`]
    .filter(Boolean)
    .join(", ");
  return `<div class="problem" role="alert"><b>${esc(err.code || "error")}</b>: ${esc(err.message)}${where ? `<div>${where}</div>` : ""}</div>`;
}

function flash(err) {
  const box = document.getElementById("flash");
  box.innerHTML = err ? problemBox(err) : "";
}

// --- token -----------------------------------------------------------------------------------------

function askToken(reason) {
  const dialog = document.getElementById("token-dialog");
  dialog.querySelector(".why").textContent = reason || "This server asks for a token.";
  if (!dialog.open) dialog.showModal();
}

function setupToken() {
  const dialog = document.getElementById("token-dialog");
  dialog.querySelector("form").addEventListener("submit", (e) => {
    e.preventDefault();
    const value = dialog.querySelector("input").value.trim();
    if (!value) return;
    token.set(value);
    dialog.close();
    dialog.querySelector("input").value = "";
    start();
  });
  document.getElementById("forget").addEventListener("click", () => {
    token.clear();
    askToken("Token forgotten. Enter one to go on.");
  });
  onAuthNeeded((p) => {
    token.clear();
    askToken(p.detail || "This server asks for a token.");
  });
}

// --- the job list ----------------------------------------------------------------------------------

function actions(job) {
  const out = [];
  if (ACTIVE.includes(job.status) && !job.cancel_requested) out.push(`<button data-act="cancel">Cancel</button>`);
  if (["succeeded", "failed", "canceled"].includes(job.status)) out.push(`<button data-act="restart-menu">Restart…</button>`);
  if (job.status !== "running") out.push(`<button data-act="delete" class="danger">Delete</button>`);
  return out.join(" ");
}

// "Restart…" opens the choice of stage in place (a list of 50 jobs draws no 50 menus up front)
function restartMenu(button) {
  const stages = (optionList?.stages || []).map((s) => `<option value="${s}">from ${s}</option>`).join("");
  const menu = h(`<span><select data-stage aria-label="restart from stage"><option value="">resume</option>${stages}</select>
    <button data-act="restart">Restart</button></span>`);
  button.replaceWith(menu);
  menu.querySelector("select").focus();
}

async function act(job, button, after) {
  const kind = button.dataset.act;
  if (kind === "restart-menu") return restartMenu(button);
  try {
    if (kind === "cancel") await api(`/v1/jobs/${job.id}/cancel`, { method: "POST" });
    if (kind === "delete") {
      if (!confirm(`Delete job ${job.id} and its files?`)) return;
      await api(`/v1/jobs/${job.id}`, { method: "DELETE" });
    }
    if (kind === "restart") {
      const stage = button.parentElement.querySelector("[data-stage]").value;
      await api(`/v1/jobs/${job.id}/restart`, { method: "POST", json: stage ? { from_stage: stage } : {} });
    }
    flash(null);
    after(kind);
  } catch (err) {
    if (err instanceof ApiError) flash(err);
    else throw err;
  }
}

function statusBadge(job) {
  const note = job.cancel_requested && job.status === "running" ? " (cancelling)" : "";
  return `<span class="badge ${job.status}">${job.status}${note}</span>`;
}

function jobRow(job) {
  const fscore = job.result && job.result.fscore !== undefined ? num(job.result.fscore) : "";
  const views = job.input ? job.input.views : "";
  return `<tr data-id="${job.id}">
    <td><a href="#/jobs/${job.id}" class="mono">${job.id.slice(0, 12)}</a></td>
    <td>${statusBadge(job)}</td>
    <td>${esc(job.stage || "")}</td>
    <td><div class="bar" title="${pct(job.progress)}"><i style="width:${width(job.progress)}"></i></div><small>${pct(job.progress)}</small></td>
    <td>${job.status === "running" ? duration(job.eta_s) : ""}</td>
    <td title="${new Date(job.created * 1000).toLocaleString()}">${age(job.created)}</td>
    <td class="num">${views}</td>
    <td class="num">${fscore}</td>
    <td class="actions">${actions(job)}</td></tr>`;
}

async function listPage(params) {
  const status = params.get("status") || "";
  const offset = Math.max(0, parseInt(params.get("offset") || "0", 10) || 0);
  const options = ['<option value="">all</option>', ...STATUSES.map((s) => `<option ${s === status ? "selected" : ""}>${s}</option>`)];
  main.innerHTML = `<section><div class="toolbar"><h1>Jobs</h1>
      <label>Status <select id="status">${options.join("")}</select></label>
      <span class="spacer"></span><span id="count"></span>
      <button id="prev">‹ Newer</button><button id="next">Older ›</button>
      <a class="button primary" href="#/submit">New job</a></div>
    <table class="jobs"><thead><tr><th>Job</th><th>Status</th><th>Stage</th><th>Progress</th><th>ETA</th><th>Age</th>
      <th class="num">Views</th><th class="num">F-score</th><th></th></tr></thead><tbody></tbody></table>
    <p id="empty" class="muted" hidden>No jobs yet: <a href="#/submit">submit one</a>.</p></section>`;
  const body = main.querySelector("tbody");
  const go = (o, s = status) => (location.hash = `#/?${new URLSearchParams({ ...(s && { status: s }), ...(o && { offset: o }) })}`);
  main.querySelector("#status").addEventListener("change", (e) => go(0, e.target.value));
  const jobs = new Map();
  let reloadTimer = null;
  const load = async () => {
    const q = new URLSearchParams({ limit: PAGE, offset, ...(status && { status }) });
    const [page] = await Promise.all([api(`/v1/jobs?${q}`), ready]); // side by side with the options
    jobs.clear();
    page.jobs.forEach((j) => jobs.set(j.id, j));
    body.innerHTML = page.jobs.map(jobRow).join("");
    main.querySelector("#count").textContent = page.total ? `${offset + 1}–${offset + page.jobs.length} of ${page.total}` : "";
    main.querySelector("#empty").hidden = page.total > 0;
    main.querySelector("#prev").disabled = offset === 0;
    main.querySelector("#next").disabled = offset + PAGE >= page.total;
  };
  const reload = () => {
    clearTimeout(reloadTimer);
    reloadTimer = setTimeout(() => load().catch(flash), 300);
  };
  main.querySelector("#prev").addEventListener("click", () => go(Math.max(0, offset - PAGE)));
  main.querySelector("#next").addEventListener("click", () => go(offset + PAGE));
  body.addEventListener("click", (e) => {
    const button = e.target.closest("button[data-act]");
    if (!button) return;
    const job = jobs.get(button.closest("tr").dataset.id);
    act(job, button, reload);
  });
  await load();
  const controller = new AbortController();
  // one stream for the whole list: every change of the caller's jobs
  stream(
    "/v1/events",
    (name, job) => {
      if (name !== "job") return;
      const known = jobs.get(job.id);
      if (known && (!status || job.status === status)) {
        jobs.set(job.id, job);
        const row = body.querySelector(`tr[data-id="${job.id}"]`);
        row.replaceWith(h(`<table><tbody>${jobRow(job)}</tbody></table>`).querySelector("tr"));
      } else if (known || (offset === 0 && (!status || job.status === status))) reload();
    },
    { signal: controller.signal },
  );
  return () => {
    controller.abort();
    clearTimeout(reloadTimer);
  };
}

// --- submit ----------------------------------------------------------------------------------------

function optionField(o) {
  const id = `opt-${o.name}`;
  const label = `<label for="${id}">${esc(o.name)}</label>`;
  const help = `<small>${esc(o.help)}</small>`;
  let input;
  if (o.choices) {
    const blank = o.nullable ? `<option value="">(default)</option>` : "";
    const choices = o.choices.map((c) => `<option ${c === o.default ? "selected" : ""}>${esc(c)}</option>`).join("");
    input = `<select id="${id}" name="${o.name}">${blank}${choices}</select>`;
  } else if (o.type === "boolean") {
    input = `<input id="${id}" name="${o.name}" type="checkbox" ${o.default ? "checked" : ""}>`;
  } else if (o.type === "integer") {
    const range = `${o.minimum !== null ? `min="${o.minimum}"` : ""} ${o.maximum !== null ? `max="${o.maximum}"` : ""}`;
    input = `<input id="${id}" name="${o.name}" type="number" step="1" ${range} placeholder="${o.default ?? "default"}">`;
  } else if (o.type === "object") {
    input = `<textarea id="${id}" name="${o.name}" rows="2" placeholder='{"loss.depth": 0.02}'></textarea>`;
  } else {
    input = `<input id="${id}" name="${o.name}" type="text" ${o.pattern ? `pattern="${esc(o.pattern)}"` : ""} placeholder="${esc(o.default ?? "")}">`;
  }
  return `<div class="field ${o.type}">${label}${input}${help}</div>`;
}

function readOptions(form) {
  const out = {};
  for (const o of optionList.options) {
    const el = form.elements[o.name];
    if (!el) continue;
    if (o.type === "boolean") {
      if (el.checked !== !!o.default) out[o.name] = el.checked;
    } else if (el.value.trim() !== "") {
      if (o.type === "integer") out[o.name] = parseInt(el.value, 10);
      else if (o.type === "object") {
        try {
          out[o.name] = JSON.parse(el.value);
        } catch {
          throw new ApiError(422, { code: "invalid_option", detail: `${o.name} must be a JSON object`, field: o.name });
        }
      } else if (el.value !== o.default) out[o.name] = el.value;
    }
  }
  return out;
}

async function submitPage() {
  await ready;
  main.innerHTML = `<section><h1>New job</h1>
    <div id="drop" class="drop" tabindex="0">
      <p><b>Drop a dataset folder or an archive here</b> (images and poses in any supported format:
        transforms.json, COLMAP, sparis.json...; .zip, .tar or .tar.gz)</p>
      <p><label class="button">Choose a folder<input id="folder" type="file" webkitdirectory multiple hidden></label>
         <label class="button">Choose an archive<input id="archive" type="file" accept=".zip,.tar,.tgz,.gz" hidden></label></p>
      <p id="picked" class="muted">Nothing chosen yet.</p></div>
    <form id="options"><h2>Options</h2><div class="grid">${optionList.options.map(optionField).join("")}</div>
      <div class="field"><label for="gt">GT mesh (optional: PLY or OBJ, the dataset's world frame, metres)</label>
        <input id="gt" type="file" accept=".ply,.obj"></div>
      <p><button id="send" class="primary" type="submit" disabled>Submit</button>
        <button id="resume" type="button" hidden>Resume upload</button></p>
      <div id="upload" hidden><div class="bar big"><i></i></div><span id="upload-text"></span></div>
      <div id="result"></div></form></section>`;
  let files = [];
  let jobId = null;
  const picked = main.querySelector("#picked");
  const send = main.querySelector("#send");
  const result = main.querySelector("#result");
  const choose = async (list, archive) => {
    result.innerHTML = "";
    try {
      files = archive ? await unpack(archive) : stripRoot(list);
    } catch (err) {
      files = [];
      result.innerHTML = problemBox(err);
    }
    jobId = null;
    const bytes = files.reduce((s, f) => s + f.blob.size, 0);
    picked.textContent = files.length
      ? `${files.length} files, ${(bytes / 1e6).toFixed(1)} MB${archive ? ` from ${archive.name}` : ""}`
      : "Nothing chosen yet.";
    send.disabled = !files.length;
  };
  const drop = main.querySelector("#drop");
  drop.addEventListener("dragover", (e) => (e.preventDefault(), drop.classList.add("over")));
  drop.addEventListener("dragleave", () => drop.classList.remove("over"));
  drop.addEventListener("drop", async (e) => {
    e.preventDefault();
    drop.classList.remove("over");
    const dropped = await fromDrop(e.dataTransfer.items);
    const archive = dropped.length === 1 && ARCHIVE.test(dropped[0].name) ? dropped[0].blob : null;
    choose(dropped, archive);
  });
  main.querySelector("#folder").addEventListener("change", (e) => choose(fromInput(e.target.files)));
  main.querySelector("#archive").addEventListener("change", (e) => e.target.files[0] && choose([], e.target.files[0]));
  const bar = main.querySelector("#upload .bar i");
  const text = main.querySelector("#upload-text");
  const resume = main.querySelector("#resume");
  const controller = new AbortController();
  const run = async () => {
    send.disabled = true;
    resume.hidden = true;
    result.innerHTML = "";
    main.querySelector("#upload").hidden = false;
    try {
      if (!jobId) {
        const job = await api("/v1/jobs", { method: "POST", json: { options: readOptions(main.querySelector("#options")) } });
        jobId = job.id;
      }
      const gt = main.querySelector("#gt").files[0];
      const all = gt ? [...files, { name: `_gt_mesh.${gt.name.split(".").pop().toLowerCase()}`, blob: gt }] : files;
      const started = performance.now();
      await uploadAll(jobId, all, {
        signal: controller.signal,
        onProgress: (sent, total) => {
          bar.style.width = width(sent / (total || 1));
          const rate = sent / Math.max((performance.now() - started) / 1000, 0.001);
          text.textContent = `${(sent / 1e6).toFixed(1)} of ${(total / 1e6).toFixed(1)} MB (${(rate / 1e6).toFixed(1)} MB/s)`;
        },
      });
      text.textContent = "Checking the dataset…";
      try {
        await api(`/v1/jobs/${jobId}/commit`, { method: "POST" });
      } catch (err) {
        if (err.status >= 400 && err.status < 500 && err.status !== 429) {
          // the dataset is refused: its upload goes (nothing was accepted); fix it and submit again
          await api(`/v1/jobs/${jobId}`, { method: "DELETE" }).catch(() => {});
          jobId = null;
          text.textContent = "Refused: nothing was kept.";
        }
        throw err;
      }
      location.hash = `#/jobs/${jobId}`;
    } catch (err) {
      if (err.name === "AbortError") return;
      result.innerHTML = problemBox(err);
      if (err.status === 0 && jobId) {
        resume.hidden = false; // the files sent stay on the server: resume sends the rest
        text.textContent += " (connection lost)";
      } else send.disabled = !files.length;
    }
  };
  main.querySelector("#options").addEventListener("submit", (e) => (e.preventDefault(), run()));
  resume.addEventListener("click", run);
  return () => controller.abort();
}

// --- one job ---------------------------------------------------------------------------------------

function timeline(job) {
  const stages = optionList.stages;
  const current = stages.indexOf(job.stage);
  return stages
    .map((s, i) => {
      const seconds = job.timings[s];
      let state = "pending",
        note = "";
      if (seconds !== undefined) (state = "done"), (note = duration(seconds));
      else if (i === current && job.status === "running") (state = "running"), (note = pct(job.stage_progress));
      else if (i === current && ["failed", "canceled"].includes(job.status)) (state = job.status), (note = job.status);
      return `<li class="${state}"><b>${s}</b><span>${note}</span></li>`;
    })
    .join("");
}

function metricsTable(m) {
  const rows = [
    ["F-score", num(m.fscore)],
    ["Precision", num(m.precision)],
    ["Recall", num(m.recall)],
    ["Accuracy", m.accuracy !== undefined ? `${num(m.accuracy * 100, 2)} cm` : ""],
    ["Completeness", m.completeness !== undefined ? `${num(m.completeness * 100, 2)} cm` : ""],
    ["Chamfer L1", m.chamfer_l1 !== undefined ? `${num(m.chamfer_l1 * 100, 2)} cm` : ""],
    ["Normal consistency", num(m.normal_consistency)],
    ["Threshold", m.threshold !== undefined ? `${num(m.threshold * 100, 1)} cm` : ""],
    ["Faces", m.mesh?.faces],
    ["Vertices", m.mesh?.vertices],
    ["Train PSNR", m.rendering?.train_psnr !== undefined ? `${num(m.rendering.train_psnr, 2)} dB` : ""],
  ].filter(([, v]) => v !== "" && v !== undefined);
  return `<table class="kv">${rows.map(([k, v]) => `<tr><th>${k}</th><td>${v}</td></tr>`).join("")}</table>`;
}

async function jobPage(id) {
  [{ SceneView, rampColour, certaintyColour }] = await Promise.all([viewer3d(), ready]);
  main.innerHTML = `<section class="job"><div class="toolbar"><h1 class="mono">${esc(id)}</h1><span id="badge"></span>
      <span class="spacer"></span><span id="acts" class="actions"></span></div>
    <div id="summary"></div><div id="error"></div>
    <div class="cols"><div><h2>Stages</h2><ol id="timeline" class="timeline"></ol></div>
      <div><h2>Downloads</h2><p id="downloads" class="muted">Results come when the job has succeeded.</p></div></div>
    <h2>Scene</h2>
    <div class="viewer-tools"><label><input type="checkbox" id="show-mesh" checked> mesh</label>
      <label><input type="checkbox" id="show-error"> coloured by error</label>
      <label><input type="checkbox" id="show-cameras" checked> cameras</label>
      <label><input type="checkbox" id="show-points" checked> prior points</label>
      <button id="reframe">Reset view</button><span id="scene-note" class="muted"></span>
      <span id="error-legend" class="ramp error" hidden><span>0</span><i></i><span>≥5 cm</span></span></div>
    <div id="scene" class="scene"></div>
    <div class="cols"><div><h2>Losses</h2><canvas id="losses" class="chart"></canvas><div id="loss-keys" class="keys"></div></div>
      <div><h2>Metrics</h2><div id="metrics" class="muted">Metrics come with the last stage.</div>
        <canvas id="pr" class="chart" hidden></canvas><div id="pr-keys" class="keys"></div></div></div>
    <h2>Views and their priors</h2>
    <p class="viewer-tools"><label>Colour by <select id="colour-by"><option value="certainty">certainty</option><option value="error">error against GT depth</option></select></label>
      <span id="views-legend" class="ramp certainty"><span id="legend-lo">0</span><i></i><span id="legend-hi">1</span></span></p>
    <div id="views" class="views muted">The views show once the priors are built.</div>
    <h2>Log</h2><pre id="log" class="log"></pre></section>`;
  const $ = (s) => main.querySelector(s);
  const controller = new AbortController();
  const signal = controller.signal;
  let job = await api(`/v1/jobs/${id}`);
  let view = null;
  const loaded = new Set();
  let lossTimer = 0;

  const scene = () => {
    if (!view) view = new SceneView($("#scene"));
    return view;
  };
  const tryLoad = async (key, fn) => {
    if (loaded.has(key)) return;
    try {
      await fn();
      loaded.add(key);
    } catch (err) {
      if (!(err instanceof ApiError) || !["result_missing", "not_ready"].includes(err.code)) throw err;
    }
  };

  const renderHead = () => {
    $("#badge").innerHTML = statusBadge(job);
    $("#acts").innerHTML = actions(job);
    const facts = [
      ["stage", job.stage || "—"],
      ["progress", pct(job.progress)],
      job.status === "running" && ["ETA", duration(job.eta_s)],
      ["views", job.input?.views ?? "—"],
      ["format", job.input?.format ?? "—"],
      ["created", new Date(job.created * 1000).toLocaleString()],
      ["attempts", job.attempts],
      job.waiting && ["waiting", job.waiting],
      ["options", `<code>${esc(JSON.stringify(job.options))}</code>`],
    ].filter(Boolean);
    $("#summary").innerHTML =
      `<div class="bar big"><i style="width:${width(job.progress)}"></i></div><dl class="facts">` +
      facts.map(([k, v]) => `<dt>${k}</dt><dd>${v}</dd>`).join("") +
      "</dl>";
    $("#error").innerHTML = job.error ? problemBox({ ...job.error, message: job.error.message }) : "";
    $("#timeline").innerHTML = timeline(job);
    if (job.status === "succeeded") {
      const links = [["ply", "PLY"], ["obj", "OBJ"], ["glb", "GLB"]]
        .map(([f, n]) => `<button data-get="/v1/jobs/${id}/mesh?format=${f}" data-name="${id}.${f}">Mesh ${n}</button>`)
        .concat([`<button data-get="/v1/jobs/${id}/metrics" data-name="${id}-metrics.json">Metrics JSON</button>`])
        .concat([`<button data-get="/v1/jobs/${id}/bundle" data-name="${id}.zarr.zip">Scene bundle (zarr, zip)</button>`]);
      if (loaded.has("error")) links.splice(3, 0, `<button data-get="/v1/jobs/${id}/mesh/error" data-name="${id}-error.ply">Error mesh PLY</button>`);
      $("#downloads").innerHTML = links.join(" ");
      $("#downloads").classList.remove("muted");
    }
  };

  const loadLosses = async () => {
    const body = await api(`/v1/jobs/${id}/losses`, { signal });
    const history = body.history;
    const keys = [...new Set(history.flatMap((h) => Object.keys(h)))].filter((k) => !["iteration", "beta"].includes(k));
    const series = keys
      .map((k) => ({ name: k, xs: history.map((h) => h.iteration), ys: history.map((h) => h[k] ?? null), width: k === "total" ? 2.5 : 1.4 }))
      .filter((s) => s.ys.some((v) => v > 0));
    lineChart($("#losses"), series, { logY: true, xLabel: "iteration" });
    $("#loss-keys").innerHTML = legend(series);
    if (!body.final) throw new ApiError(409, { code: "not_ready", detail: "training still runs" });
  };

  const loadMetrics = async () => {
    const m = await api(`/v1/jobs/${id}/metrics`, { signal });
    $("#metrics").innerHTML = metricsTable(m);
    $("#metrics").classList.remove("muted");
    if (m.curve) {
      const c = m.curve;
      const xs = c.threshold_m.map((t) => t * 100);
      const series = [
        { name: "precision", xs, ys: c.precision },
        { name: "recall", xs, ys: c.recall },
        { name: "F-score", xs, ys: c.precision.map((p, i) => (p + c.recall[i] ? (2 * p * c.recall[i]) / (p + c.recall[i]) : 0)), width: 2.5 },
      ];
      $("#pr").hidden = false;
      lineChart($("#pr"), series, { yMin: 0, yMax: 1, xLabel: "threshold, cm", vline: (m.threshold || 0.05) * 100, format: (v) => v.toFixed(1) });
      $("#pr-keys").innerHTML = legend(series) + ` <span class="muted">dashed: the F-score's threshold</span>`;
    }
  };

  const loadViews = async () => {
    const priors = await api(`/v1/jobs/${id}/priors`, { signal });
    const select = $("#colour-by");
    select.querySelector('[value="error"]').disabled = !priors.has_gt_depth;
    if (priors.has_gt_depth) select.value = "error";
    const box = $("#views");
    box.classList.remove("muted");
    box.innerHTML = priors.views
      .map(
        (v) => `<figure data-view="${v.view}"><canvas></canvas><img class="source" alt="its source view" title="its source view, ${esc(v.source_name ?? "none")}" hidden><figcaption><b>${esc(v.name)}</b>
          source ${v.source_name !== null ? esc(v.source_name) : "none"} · ${v.triangulated} triangulated${v.plane ? ` + ${v.plane} plane` : ""}
          ${v.mean_certainty !== null ? ` · certainty ${num(v.mean_certainty, 2)}` : ""}${v.median_error_m !== null ? ` · median error ${num(v.median_error_m * 100, 1)} cm` : ""}</figcaption></figure>`,
      )
      .join("");
    const draws = [];
    const urls = new Map();
    for (const v of priors.views) {
      const [url, pix] = await Promise.all([blobUrl(`/v1/jobs/${id}/views/${v.view}/image`, signal), api(`/v1/jobs/${id}/views/${v.view}/priors`, { signal })]);
      urls.set(v.view, url);
      const img = new Image();
      img.src = url;
      await img.decode();
      const canvas = box.querySelector(`[data-view="${v.view}"] canvas`);
      const draw = () => {
        canvas.width = img.naturalWidth;
        canvas.height = img.naturalHeight;
        const g = canvas.getContext("2d");
        g.drawImage(img, 0, 0);
        const r = Math.max(1.5, img.naturalWidth / 250);
        const byError = select.value === "error" && pix.error;
        pix.u.forEach((u, i) => {
          const e = byError ? pix.error[i] : null;
          if (byError && e === null) return;
          const c = byError ? rampColour(e / priors.error_scale_m) : certaintyColour(pix.certainty[i]);
          g.fillStyle = `rgb(${c.map((x) => Math.round(x * 255)).join(",")})`;
          g.beginPath();
          g.arc(u + 0.5, pix.v[i] + 0.5, r, 0, 2 * Math.PI);
          g.fill();
        });
      };
      draws.push(draw);
      draw();
    }
    // each view's source view (the angular filter's choice), small, in the corner of its image
    for (const v of priors.views) {
      const thumb = box.querySelector(`[data-view="${v.view}"] img.source`);
      if (urls.has(v.source)) Object.assign(thumb, { src: urls.get(v.source), hidden: false });
    }
    const legendFor = () => {
      const byError = select.value === "error";
      $("#views-legend").className = `ramp ${byError ? "error" : "certainty"}`;
      $("#legend-lo").textContent = byError ? "0" : "certainty 0";
      $("#legend-hi").textContent = byError ? `≥${priors.error_scale_m * 100} cm` : "1";
    };
    legendFor();
    select.addEventListener("change", () => (draws.forEach((d) => d()), legendFor()));
  };

  // each artefact is asked for once the stage that writes it has finished (job.timings), never before
  const refresh = async () => {
    renderHead();
    const done = (stage) => job.timings[stage] !== undefined;
    if (done("sampling"))
      await tryLoad("cameras", async () => {
        const cams = await api(`/v1/jobs/${id}/cameras`, { signal });
        scene().addCameras(cams);
        scene().show("cameras", $("#show-cameras").checked);
        if (!loaded.has("mesh")) scene().frame();
        $("#scene-note").textContent = `${cams.views.filter((v) => v.selected).length} of ${cams.views.length} views selected (orange)`;
      });
    if (done("priors")) {
      await tryLoad("points", async () => {
        const points = await api(`/v1/jobs/${id}/priors/points`, { signal });
        scene().addPoints(points, !!points.error);
        scene().show("points", $("#show-points").checked);
        if (!loaded.has("mesh")) scene().frame();
      });
      await tryLoad("views", loadViews);
    }
    const now = performance.now();
    if ((job.stage === "training" || done("training")) && !loaded.has("losses") && (done("training") || now - lossTimer > 2000)) {
      lossTimer = now;
      await tryLoad("losses", loadLosses);
    }
    if (job.status === "succeeded") {
      await tryLoad("mesh", async () => {
        const buffer = await (await api(`/v1/jobs/${id}/mesh?format=ply`, { raw: true, signal })).arrayBuffer();
        const n = scene().addMesh("mesh", buffer);
        if (!pointsTouched) $("#show-points").checked = false; // the mesh says more than its priors
        layerToggles();
        scene().frame();
        $("#scene-note").textContent += ` · mesh ${n} vertices`;
      });
      if (job.result?.fscore !== undefined) // a GT mesh was given: the metrics stage coloured the mesh by error
        await tryLoad("error", async () => {
          const buffer = await (await api(`/v1/jobs/${id}/mesh/error`, { raw: true, signal })).arrayBuffer();
          scene().addMesh("error", buffer);
          scene().show("error", false);
        });
      renderHead(); // its downloads list the error mesh once it is there
      $("#show-error").disabled = !loaded.has("error");
      await tryLoad("metrics", loadMetrics);
    }
  };
  $("#show-error").disabled = true;
  const layerToggles = () => {
    if (!view) return;
    const byError = $("#show-error").checked && loaded.has("error");
    view.show("mesh", $("#show-mesh").checked && !byError);
    view.show("error", $("#show-mesh").checked && byError);
    view.show("cameras", $("#show-cameras").checked);
    view.show("points", $("#show-points").checked);
    $("#error-legend").hidden = !byError;
  };
  let pointsTouched = false;
  $("#show-points").addEventListener("change", () => (pointsTouched = true));
  for (const el of ["#show-mesh", "#show-error", "#show-cameras", "#show-points"]) $(el).addEventListener("change", layerToggles);
  $("#reframe").addEventListener("click", () => view && view.frame());
  main.addEventListener("click", (e) => {
    const get = e.target.closest("button[data-get]");
    if (get) download(get.dataset.get, get.dataset.name).catch(flash);
    const button = e.target.closest("#acts button[data-act]");
    if (button) act(job, button, (kind) => (kind === "delete" ? (location.hash = "#/") : api(`/v1/jobs/${id}`).then((j) => ((job = j), renderHead(), follow()))));
  });
  await refresh().catch(flash);
  const log = $("#log");
  let busy = false,
    again = false;
  const update = async () => {
    if (busy) return void (again = true);
    busy = true;
    try {
      await refresh();
    } catch (err) {
      if (err.name !== "AbortError") flash(err);
    }
    busy = false;
    if (again) (again = false), update();
  };
  let following = null;
  const follow = () => {
    if (following) following.abort();
    following = new AbortController();
    signal.addEventListener("abort", () => following.abort());
    log.textContent = "";
    stream(
      `/v1/jobs/${id}/events`,
      (name, data) => {
        if (name === "log") {
          const stick = log.scrollTop + log.clientHeight >= log.scrollHeight - 4;
          log.textContent += `${new Date(data.time * 1000).toLocaleTimeString()}  ${data.line}\n`;
          if (stick) log.scrollTop = log.scrollHeight;
        } else if (name === "job") {
          job = { ...job, ...data };
          update();
        } else if (name === "deleted") location.hash = "#/";
      },
      { signal: following.signal, done: () => !ACTIVE.includes(job.status) },
    );
  };
  follow();
  return () => {
    controller.abort();
    if (view) view.dispose();
  };
}

// --- the frame -------------------------------------------------------------------------------------

async function route() {
  cleanup();
  cleanup = () => {};
  flash(null);
  const hash = location.hash || "#/";
  const [path, query] = hash.slice(1).split("?");
  document.querySelectorAll("nav a").forEach((a) => a.classList.toggle("here", a.getAttribute("href") === `#${path}`));
  try {
    let done;
    const job = path.match(/^\/jobs\/([A-Za-z0-9_-]+)$/);
    if (job) done = await jobPage(job[1]);
    else if (path === "/submit") done = await submitPage();
    else done = await listPage(new URLSearchParams(query || ""));
    cleanup = done || cleanup;
  } catch (err) {
    if (!(err instanceof ApiError)) throw err;
    main.innerHTML = `<section>${problemBox(err)}<p><a href="#/">Back to the jobs</a></p></section>`;
  }
}

let ready = null; // the server's info and options, asked for once, beside the first page's own data

async function start() {
  ready = Promise.all([api("/v1/info"), api("/v1/options")]).then(([i, o]) => {
    [info, optionList] = [i, o];
    document.getElementById("server").textContent = `Sparis ${info.version} · ${info.executor} · ${info.running} running, ${info.queued} queued`;
    document.getElementById("forget").hidden = !info.auth;
  });
  ready.catch(() => {}); // a 401 opens the token dialog; the page reports the rest
  route();
}

setupToken();
window.addEventListener("hashchange", route);
start();

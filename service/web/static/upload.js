// A dataset from the user's disk, as [{name, blob}] with names relative to the dataset's root: a
// dropped or chosen folder, loose files, or an archive (.zip, .tar, .tar.gz) unpacked here so that it
// too goes up one file at a time, and a dropped connection resumes at the file it stopped in.
import { api, put, ApiError } from "./api.js";

export const ARCHIVE = /\.(zip|tar|tgz|tar\.gz)$/i;

// the names' one common top folder is the dataset's root, not part of its paths
export function stripRoot(files) {
  const first = files.map((f) => f.name.split("/")[0]);
  const shared = files.length > 0 && files.every((f, i) => f.name.includes("/") && first[i] === first[0]);
  return shared ? files.map((f) => ({ ...f, name: f.name.slice(first[0].length + 1) })) : files;
}

// DataTransfer items of a drop -> files, folders walked (webkitGetAsEntry)
export async function fromDrop(items) {
  const out = [];
  const walk = async (entry, prefix) => {
    if (entry.isFile) {
      const file = await new Promise((res, rej) => entry.file(res, rej));
      out.push({ name: prefix + entry.name, blob: file });
    } else if (entry.isDirectory) {
      const reader = entry.createReader();
      for (;;) {
        const batch = await new Promise((res, rej) => reader.readEntries(res, rej));
        if (!batch.length) break;
        for (const child of batch) await walk(child, prefix + entry.name + "/");
      }
    }
  };
  for (const entry of [...items].map((i) => i.webkitGetAsEntry && i.webkitGetAsEntry()).filter(Boolean))
    await walk(entry, "");
  return out;
}

// an <input type=file webkitdirectory> or multiple choice -> files
export function fromInput(fileList) {
  return [...fileList].map((f) => ({ name: f.webkitRelativePath || f.name, blob: f }));
}

const hidden = (name) => name.split("/").some((p) => p.startsWith(".") || p === "__MACOSX");

// one archive -> its files (regular files only)
export async function unpack(file) {
  const name = file.name.toLowerCase();
  let entries;
  if (name.endsWith(".zip")) entries = await unzip(file);
  else {
    const tar = /\.(tgz|tar\.gz)$/.test(name)
      ? await new Response(file.stream().pipeThrough(new DecompressionStream("gzip"))).blob()
      : file;
    entries = await untar(tar);
  }
  return stripRoot(entries.filter((e) => !hidden(e.name)));
}

const u16 = (v, o) => v.getUint16(o, true);
const u32 = (v, o) => v.getUint32(o, true);
const text = (bytes) => new TextDecoder().decode(bytes);

async function unzip(file) {
  const tailSize = Math.min(file.size, 65557);
  const tail = new DataView(await file.slice(file.size - tailSize).arrayBuffer());
  let end = -1;
  for (let i = tailSize - 22; i >= 0; i--)
    if (u32(tail, i) === 0x06054b50) {
      end = i;
      break;
    }
  if (end < 0) throw new ApiError(400, { code: "invalid_archive", detail: `${file.name} is not a zip archive` });
  const count = u16(tail, end + 10),
    dirSize = u32(tail, end + 12),
    dirStart = u32(tail, end + 16);
  if (dirStart === 0xffffffff || count === 0xffff)
    throw new ApiError(400, { code: "invalid_archive", detail: `${file.name} is a zip64 archive: unpack it and drop the folder` });
  const dir = new DataView(await file.slice(dirStart, dirStart + dirSize).arrayBuffer());
  const out = [];
  for (let i = 0, p = 0; i < count; i++) {
    if (u32(dir, p) !== 0x02014b50) throw new ApiError(400, { code: "invalid_archive", detail: `${file.name}: a damaged zip directory` });
    const method = u16(dir, p + 10),
      packed = u32(dir, p + 20),
      nameLen = u16(dir, p + 28),
      extraLen = u16(dir, p + 30),
      commentLen = u16(dir, p + 32),
      local = u32(dir, p + 42);
    const entry = text(new Uint8Array(dir.buffer, p + 46, nameLen));
    p += 46 + nameLen + extraLen + commentLen;
    if (entry.endsWith("/")) continue;
    const head = new DataView(await file.slice(local, local + 30).arrayBuffer());
    const start = local + 30 + u16(head, 26) + u16(head, 28);
    const data = file.slice(start, start + packed);
    if (method === 0) out.push({ name: entry, blob: data });
    else if (method === 8)
      out.push({ name: entry, blob: await new Response(data.stream().pipeThrough(new DecompressionStream("deflate-raw"))).blob() });
    else throw new ApiError(400, { code: "invalid_archive", detail: `${file.name}: ${entry} uses zip method ${method}` });
  }
  return out;
}

async function untar(blob) {
  const out = [];
  let offset = 0,
    longName = null;
  while (offset + 512 <= blob.size) {
    const head = new Uint8Array(await blob.slice(offset, offset + 512).arrayBuffer());
    if (head.every((b) => b === 0)) break;
    const field = (a, b) => text(head.subarray(a, b)).replace(/\0.*$/s, "");
    const size = parseInt(field(124, 136).trim() || "0", 8);
    const type = String.fromCharCode(head[156] || 48);
    const prefix = field(257, 263).startsWith("ustar") ? field(345, 500) : "";
    let name = longName || (prefix ? prefix + "/" : "") + field(0, 100);
    longName = null;
    const data = blob.slice(offset + 512, offset + 512 + size);
    offset += 512 + Math.ceil(size / 512) * 512;
    if (type === "L") longName = text(new Uint8Array(await data.arrayBuffer())).replace(/\0.*$/s, "");
    else if (type === "x") {
      const m = text(new Uint8Array(await data.arrayBuffer())).match(/\d+ path=([^\n]*)\n/);
      if (m) longName = m[1];
    } else if (type === "0" || type === "\0" || type === "7") out.push({ name: name.replace(/^\.\//, ""), blob: data });
  }
  return out;
}

// Upload files to an uploading job, skipping what the server already has (same name and size), `lanes`
// at a time; a dropped connection is retried with backoff, then the promise rejects with code
// "network" so the page can offer to resume. onProgress(sentBytes, totalBytes).
export async function uploadAll(jobId, files, { onProgress, signal, lanes = 3, tries = 4 } = {}) {
  const have = new Map((await api(`/v1/jobs/${jobId}/files`, { signal })).files.map((f) => [f.name, f.size]));
  const todo = files.filter((f) => have.get(f.name) !== f.blob.size);
  const total = files.reduce((s, f) => s + f.blob.size, 0);
  let done = total - todo.reduce((s, f) => s + f.blob.size, 0);
  const moving = new Map();
  const report = () => onProgress && onProgress(done + [...moving.values()].reduce((a, b) => a + b, 0), total);
  report();
  const queue = [...todo];
  const lane = async () => {
    for (let f = queue.shift(); f; f = queue.shift()) {
      const path = `/v1/jobs/${jobId}/files/${f.name.split("/").map(encodeURIComponent).join("/")}`;
      for (let attempt = 1; ; attempt++) {
        try {
          await put(path, f.blob, (n) => (moving.set(f.name, n), report()), signal);
          break;
        } catch (err) {
          moving.delete(f.name);
          if (!(err instanceof ApiError) || err.status !== 0 || attempt >= tries) throw err;
          await new Promise((r) => setTimeout(r, 500 * 2 ** attempt));
        }
      }
      moving.delete(f.name);
      done += f.blob.size;
      report();
    }
  };
  await Promise.all(Array.from({ length: lanes }, lane));
}

// Renders .glb files with three.js in headless Chromium (WebGL on
// SwiftShader), all in one browser (its start is most of the time), and
// writes what the page posts back for each: PREFIX_picture.png (the shaded
// view), PREFIX_flat.png (the same without the normal map) and
// PREFIX_silhouette.png (white where the donut covers a pixel's centre).
//   node tools/interop/threejs_render.mjs [--headlight-only] FILE.glb PREFIX [FILE.glb PREFIX ...] WIDTHxHEIGHT [CHROMIUM]
// A small HTTP server on 127.0.0.1 serves the page, three.js (node_modules)
// and the model; the run ends when the page has posted the pictures, or
// fails with the page's error. Exit 0 on success, 1 on the page's failure or
// when a picture is not its file's camera's: the page must project with the
// aspect ratio the file's camera has (not one of its own), and the viewport
// WIDTHxHEIGHT must have that aspect within half a pixel of width. One line
// per file.
// DONUT_THREEJS_FAULT=a,b (for the tests' mutation checks) injects faults:
// "aspect=X" serves each .glb with its camera's aspectRatio replaced by X (a
// wrong export); the others go to the page (threejs_page.html lists them).
import {spawn} from 'node:child_process';
import fs from 'node:fs';
import http from 'node:http';
import os from 'node:os';
import path from 'node:path';
import {fileURLToPath} from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
const headlightOnly = process.argv[2] === '--headlight-only';  // no room: the page's ?room=0
const args = process.argv.slice(headlightOnly ? 3 : 2);
const sizeAt = args.findIndex((a) => /^\d+x\d+$/.test(a));
const [size, chromiumPath = 'chromium'] = args.slice(sizeAt);
if (sizeAt < 2 || sizeAt % 2 !== 0) {
  console.error('usage: node threejs_render.mjs [--headlight-only] FILE.glb PREFIX [FILE.glb PREFIX ...] WIDTHxHEIGHT [CHROMIUM]');
  process.exit(2);
}
const [width, height] = size.split('x').map(Number);
const faults = (process.env.DONUT_THREEJS_FAULT ?? '').split(',').filter(Boolean);
const aspectFault = faults.find((f) => f.startsWith('aspect='));
const pageFaults = faults.filter((f) => f !== aspectFault);

// A .glb: a 12-byte header, a JSON chunk (padded with spaces), a BIN chunk.
function glbJson(bytes, glb) {
  if (bytes.readUInt32LE(0) !== 0x46546c67 || bytes.readUInt32LE(16) !== 0x4e4f534a) throw new Error(`${glb} is not a .glb`);
  return JSON.parse(bytes.subarray(20, 20 + bytes.readUInt32LE(12)).toString());
}
function withJson(bytes, json) {
  let text = Buffer.from(JSON.stringify(json));
  text = Buffer.concat([text, Buffer.alloc((4 - text.length % 4) % 4, 0x20)]);
  const rest = bytes.subarray(20 + bytes.readUInt32LE(12));
  const header = Buffer.alloc(20);
  header.writeUInt32LE(0x46546c67, 0);
  header.writeUInt32LE(2, 4);
  header.writeUInt32LE(20 + text.length + rest.length, 8);
  header.writeUInt32LE(text.length, 12);
  header.writeUInt32LE(0x4e4f534a, 16);
  return Buffer.concat([header, text, rest]);
}
function loadModel(glb, prefix) {
  let bytes = fs.readFileSync(glb);
  if (aspectFault) {
    const json = glbJson(bytes, glb);
    json.cameras[0].perspective.aspectRatio = Number(aspectFault.slice('aspect='.length));
    bytes = withJson(bytes, json);
  }
  return {glb, prefix, bytes, fileAspect: glbJson(bytes, glb).cameras?.[0]?.perspective?.aspectRatio};
}
const models = [];
for (let i = 0; i < sizeAt; i += 2) models.push(loadModel(args[i], args[i + 1]));

// The page's report: the camera must be the file's, the viewport its shape.
function aspectProblems(report, fileAspect) {
  const problems = [];
  if (!(fileAspect > 0)) problems.push(`the file's camera has no aspectRatio (${fileAspect})`);
  else {
    if (!(Math.abs(report.cameraAspect - fileAspect) <= 1e-6 * fileAspect))
      problems.push(`three.js projects with aspect ${report.cameraAspect}, the file's camera has ${fileAspect}`);
    if (!(Math.abs(width - fileAspect * height) <= 0.5))
      problems.push(`the viewport ${width}x${height} (aspect ${width / height}) is not the camera's aspect ${fileAspect}`);
  }
  return problems;
}const types = {'.html': 'text/html', '.js': 'text/javascript', '.glb': 'model/gltf-binary'};

function serveFile(res, file) {
  fs.readFile(file, (err, data) => {
    if (err) {
      res.writeHead(404).end();
      return;
    }
    res.writeHead(200, {'Content-Type': types[path.extname(file)] ?? 'application/octet-stream'}).end(data);
  });
}

function body(req) {
  return new Promise((resolve) => {
    const parts = [];
    req.on('data', (p) => parts.push(p));
    req.on('end', () => resolve(Buffer.concat(parts)));
  });
}

let browser;
let log = "";
let finished = false;
function finish(code, message) {
  if (finished) return;
  finished = true;
  console.log(message);
  if (browser) process.kill(-browser.pid, 'SIGKILL');  // the browser and its helper processes
  server.close();
  process.exitCode = code;
}

const server = http.createServer(async (req, res) => {
  const url = new URL(req.url, 'http://localhost');
  if (req.method === 'POST') {
    const data = await body(req);
    res.writeHead(200).end();
    const result = url.pathname.match(/^\/result\/(\d+)\/(\w+)$/);
    if (result && models[Number(result[1])]) {
      fs.writeFileSync(`${models[Number(result[1])].prefix}_${result[2]}.png`, data);
    } else if (url.pathname === '/done') {
      if (process.env.DONUT_THREEJS_LOG) console.log(log);
      const report = JSON.parse(data.toString());
      const faultNote = faults.length ? ` (faults injected: ${faults.join(', ')})` : '';
      let failed = report.models.length !== models.length;
      const lines = models.map((model, i) => {
        const drawn = report.models[i] ?? {};
        const problems = aspectProblems(drawn, model.fileAspect);
        failed = failed || problems.length > 0;
        return problems.length
          ? `three.js: ${model.glb}: ${problems.join('; ')}${faultNote}`
          : `three.js r${threeRevision()} in Chromium (${report.renderer}): ${model.glb}: camera aspect ` +
            `${drawn.cameraAspect} (the file's ${model.fileAspect}), ${drawn.materials} material(s), ` +
            `${drawn.normalMaps} with a normal map${faultNote}: wrote ${model.prefix}_picture.png, ` +
            `${model.prefix}_flat.png, ${model.prefix}_silhouette.png`;
      });
      finish(failed ? 1 : 0, lines.join('\n'));
    } else {
      finish(1, `the page failed: ${data.toString()}`);
    }
    return;
  }
  if (url.pathname === '/index.html') serveFile(res, path.join(here, 'threejs_page.html'));
  else if (/^\/model\/\d+\.glb$/.test(url.pathname) && models[Number(url.pathname.slice(7, -4))])
    res.writeHead(200, {'Content-Type': types['.glb']}).end(models[Number(url.pathname.slice(7, -4))].bytes);
  else if (url.pathname.startsWith('/three/')) {
    const file = path.normalize(path.join(here, 'node_modules', url.pathname));
    if (!file.startsWith(path.join(here, 'node_modules', 'three'))) res.writeHead(403).end();
    else serveFile(res, file);
  } else res.writeHead(404).end();
});

function threeRevision() {
  return JSON.parse(fs.readFileSync(path.join(here, 'node_modules/three/package.json'))).version;
}

// A page that never answers (no WebGL, a script error before the handler)
// must not hang the test run.
setTimeout(() => finish(1, 'the page posted nothing in 120 s'), 120000).unref();

server.listen(0, '127.0.0.1', () => {
  const {port} = server.address();
  const profile = fs.mkdtempSync(path.join(os.tmpdir(), 'donut-chromium-'));
  browser = spawn(chromiumPath, [
    '--enable-logging=stderr', '--v=0',
    '--headless=new', '--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
    '--enable-webgl', '--ignore-gpu-blocklist', '--no-first-run', '--disable-extensions',
    `--user-data-dir=${profile}`, `--window-size=${width},${height}`,
    `http://127.0.0.1:${port}/index.html?width=${width}&height=${height}&models=${models.length}` +
      `&room=${headlightOnly ? 0 : 1}` +
      `&fault=${encodeURIComponent(pageFaults.join(','))}`,
  ], {stdio: ['ignore', 'ignore', 'pipe'], detached: true});

  browser.stderr.on('data', (d) => { log += d; });
  browser.on('exit', (code) => {
    fs.rmSync(profile, {recursive: true, force: true, maxRetries: 10});
    finish(1, `chromium exited (${code}) before the page finished:\n${log.slice(-2000)}`);
  });
});

// Renders a .glb with three.js in headless Chromium (WebGL on SwiftShader)
// and writes what the page posts back: PREFIX_picture.png (the shaded view)
// and PREFIX_silhouette.png (white where the donut covers a pixel's centre).
//   node tools/interop/threejs_render.mjs FILE.glb PREFIX WIDTHxHEIGHT [CHROMIUM]
// A small HTTP server on 127.0.0.1 serves the page, three.js (node_modules)
// and the model; the run ends when the page has posted both pictures, or
// fails with the page's error. Exit 0 on success.
import {spawn} from 'node:child_process';
import fs from 'node:fs';
import http from 'node:http';
import os from 'node:os';
import path from 'node:path';
import {fileURLToPath} from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
const [glb, prefix, size, chromiumPath = 'chromium'] = process.argv.slice(2);
if (!glb || !prefix || !/^\d+x\d+$/.test(size ?? '')) {
  console.error('usage: node threejs_render.mjs FILE.glb PREFIX WIDTHxHEIGHT [CHROMIUM]');
  process.exit(2);
}
const [width, height] = size.split('x').map(Number);
const types = {'.html': 'text/html', '.js': 'text/javascript', '.glb': 'model/gltf-binary'};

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
    if (url.pathname.startsWith('/result/')) {
      fs.writeFileSync(`${prefix}_${path.basename(url.pathname)}.png`, data);
    } else if (url.pathname === '/done') {
      if (process.env.DONUT_THREEJS_LOG) console.log(log);
      finish(0, `three.js r${threeRevision()} in Chromium (${data.toString()}): wrote ${prefix}_picture.png, ${prefix}_silhouette.png`);
    } else {
      finish(1, `the page failed: ${data.toString()}`);
    }
    return;
  }
  if (url.pathname === '/index.html') serveFile(res, path.join(here, 'threejs_page.html'));
  else if (url.pathname === '/model.glb') serveFile(res, path.resolve(glb));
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
    `http://127.0.0.1:${port}/index.html?width=${width}&height=${height}`,
  ], {stdio: ['ignore', 'ignore', 'pipe'], detached: true});

  browser.stderr.on('data', (d) => { log += d; });
  browser.on('exit', (code) => {
    fs.rmSync(profile, {recursive: true, force: true, maxRetries: 10});
    finish(1, `chromium exited (${code}) before the page finished:\n${log.slice(-2000)}`);
  });
});

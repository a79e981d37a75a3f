// Build the browser viewer into ../tonguepipe/viewer/static (committed): `npm ci && npm run build`.
// One classic (non-module) script so that index.html works from a plain folder (file://) with no server.
// static/BUILD.json records a hash of the sources, so a test can tell a stale bundle without Node.js.
import { build } from 'esbuild';
import { createHash } from 'node:crypto';
import { copyFileSync, mkdirSync, readFileSync, readdirSync, writeFileSync } from 'node:fs';

const out = new URL('../tonguepipe/viewer/static/', import.meta.url).pathname;
mkdirSync(out, { recursive: true });
await build({
  entryPoints: ['src/main.js'],
  bundle: true,
  minify: true,
  format: 'iife',
  target: ['es2020'],
  legalComments: 'eof',
  outfile: `${out}viewer.js`,
  logLevel: 'info',
});
for (const f of ['index.html', 'viewer.css']) copyFileSync(`src/${f}`, `${out}${f}`);

// sha256 over "name\0content\0" of src/* (sorted), build.mjs, package.json and package-lock.json
const inputs = [...readdirSync('src').sort().map((f) => `src/${f}`), 'build.mjs', 'package.json', 'package-lock.json'];
const h = createHash('sha256');
for (const f of inputs) h.update(`${f}\0`).update(readFileSync(f)).update('\0');
const lock = JSON.parse(readFileSync('package-lock.json', 'utf8'));
const version = (name) => lock.packages[`node_modules/${name}`].version;
writeFileSync(`${out}BUILD.json`, `${JSON.stringify({
  sources_sha256: h.digest('hex'),
  inputs,
  three: version('three'),
  esbuild: version('esbuild'),
  node: process.version,
  command: 'cd viewer-src && npm ci && npm run build',
}, null, 1)}\n`);

// Build the browser viewer into ../tonguepipe/viewer/static (committed): `npm ci && npm run build`.
// One classic (non-module) script so that index.html works from a plain folder (file://) with no server.
import { build } from 'esbuild';
import { copyFileSync, mkdirSync } from 'node:fs';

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

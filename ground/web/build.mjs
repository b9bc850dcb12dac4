// Bundles the dashboard into one directory the ground server serves as it is (--web-root):
// index.html, app.js (every module and uPlot in one file), app.css, uPlot.min.css.
// Nothing is fetched at run time. Usage: node build.mjs [--out DIR] (default: dist).
import * as esbuild from 'esbuild';
import { copyFile, mkdir } from 'node:fs/promises';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
const outIndex = process.argv.indexOf('--out');
const out = path.resolve(outIndex > 0 ? process.argv[outIndex + 1] : path.join(here, 'dist'));

await mkdir(out, { recursive: true });
await esbuild.build({
  entryPoints: [path.join(here, 'src/main.js')],
  bundle: true,
  format: 'esm',
  target: 'es2020',
  minify: true,
  sourcemap: true,
  outfile: path.join(out, 'app.js'),
  logLevel: 'warning',
});
await copyFile(path.join(here, 'src/index.html'), path.join(out, 'index.html'));
await copyFile(path.join(here, 'src/app.css'), path.join(out, 'app.css'));
await copyFile(path.join(here, 'node_modules/uplot/dist/uPlot.min.css'), path.join(out, 'uPlot.min.css'));
console.log(`ground/web: dashboard bundled into ${out}`);

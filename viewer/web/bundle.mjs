// node bundle.mjs OUTFILE: bundles src/main.js with three.js into one minified
// script for inlining into the viewer page (run by viewer/CMakeLists.txt).
import { build } from 'esbuild';
import { fileURLToPath } from 'node:url';

const outfile = process.argv[2];
if (!outfile) {
  console.error('usage: node bundle.mjs OUTFILE');
  process.exit(2);
}
await build({
  entryPoints: [fileURLToPath(new URL('src/main.js', import.meta.url))],
  bundle: true,
  format: 'iife',
  minify: true,
  target: 'es2020',
  legalComments: 'none',
  logLevel: 'warning',
  outfile,
});

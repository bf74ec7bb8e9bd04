// Builds the page of `servolab lab` from web/src into crates/servolab-lab/assets/:
// index.html, app.js (the page and its libraries, uPlot and three.js, bundled and minified
// by esbuild), app.css, LICENSES.txt (the bundled libraries' licences) and SOURCES.sha256
// (a hash of every input of the build, so a test can tell the committed bundle from a stale
// one without npm).
//
//   node build.mjs            # build
//   node build.mjs --check    # exit 1 when the committed bundle does not match the sources:
//                             # the recorded hash always; with node_modules present, also
//                             # byte for byte against a fresh build in memory
import { createHash } from 'node:crypto';
import { existsSync, mkdirSync, readFileSync, readdirSync, writeFileSync } from 'node:fs';
import { dirname, join, relative } from 'node:path';
import { fileURLToPath } from 'node:url';

const here = dirname(fileURLToPath(import.meta.url));
const out = join(here, '..', 'crates', 'servolab-lab', 'assets');
const check = process.argv.includes('--check');

/** Every input of the build, sorted: web/src/**, build.mjs, package.json, package-lock.json. */
function inputs() {
  const files = [];
  const walk = (dir) => {
    for (const e of readdirSync(dir, { withFileTypes: true })) {
      const p = join(dir, e.name);
      if (e.isDirectory()) walk(p);
      else files.push(p);
    }
  };
  walk(join(here, 'src'));
  files.push(join(here, 'build.mjs'), join(here, 'package.json'), join(here, 'package-lock.json'));
  return files.map((p) => relative(here, p).split('\\').join('/')).sort();
}

/** sha256 over (path, NUL, contents with \r\n read as \n, NUL) of every input. */
function sourcesHash() {
  const h = createHash('sha256');
  for (const f of inputs()) {
    h.update(f + '\0');
    h.update(readFileSync(join(here, f), 'utf8').replace(/\r\n/g, '\n') + '\0');
  }
  return h.digest('hex');
}

const LIBS = [
  ['uPlot', 'uplot', 'LICENSE'],
  ['three.js', 'three', 'LICENSE'],
];

async function build() {
  const esbuild = await import('esbuild');
  const hash = sourcesHash();
  const common = { bundle: true, minify: true, write: false, legalComments: 'none', logLevel: 'warning' };
  const js = await esbuild.build({
    ...common,
    entryPoints: [join(here, 'src', 'main.js')],
    format: 'esm',
    target: 'es2022',
    banner: { js: `/* servolab lab, built from web/ (sources sha256 ${hash}); licences: LICENSES.txt */` },
  });
  const css = await esbuild.build({
    ...common,
    entryPoints: [join(here, 'src', 'app.css')],
    banner: { css: `/* servolab lab (sources sha256 ${hash}) */` },
  });
  const pkgVersion = (name) => JSON.parse(readFileSync(join(here, 'node_modules', name, 'package.json'), 'utf8')).version;
  let licences = 'Libraries bundled into app.js and app.css of the servolab lab, with their licences.\n';
  for (const [title, name, file] of LIBS) {
    licences += `\n${'='.repeat(78)}\n${title} ${pkgVersion(name)} (npm package "${name}")\n${'='.repeat(78)}\n\n`;
    licences += readFileSync(join(here, 'node_modules', name, file), 'utf8').trim() + '\n';
  }
  return {
    'index.html': readFileSync(join(here, 'src', 'index.html'), 'utf8'),
    'app.js': js.outputFiles[0].text,
    'app.css': css.outputFiles[0].text,
    'LICENSES.txt': licences,
    'SOURCES.sha256': hash + '\n',
  };
}

if (check) {
  const recorded = existsSync(join(out, 'SOURCES.sha256')) ? readFileSync(join(out, 'SOURCES.sha256'), 'utf8').trim() : '(none)';
  const now = sourcesHash();
  if (recorded !== now) {
    console.error(`bundle check: crates/servolab-lab/assets/SOURCES.sha256 is ${recorded}, the sources hash to ${now}: run \`npm run build\` in web/ and commit the assets`);
    process.exit(1);
  }
  if (existsSync(join(here, 'node_modules', 'esbuild'))) {
    const files = await build();
    for (const [name, text] of Object.entries(files)) {
      const p = join(out, name);
      if (!existsSync(p) || readFileSync(p, 'utf8') !== text) {
        console.error(`bundle check: crates/servolab-lab/assets/${name} differs from a fresh build: run \`npm run build\` in web/ and commit the assets`);
        process.exit(1);
      }
    }
    console.log(`bundle check: the committed assets are the build of the sources (sha256 ${now}), byte for byte`);
  } else {
    console.log(`bundle check: the recorded sources hash matches (sha256 ${now}); node_modules absent, no rebuild`);
  }
} else {
  const files = await build();
  mkdirSync(out, { recursive: true });
  for (const [name, text] of Object.entries(files)) writeFileSync(join(out, name), text);
  console.log(`built ${Object.keys(files).join(', ')} into ${relative(process.cwd(), out) || out} (${(files['app.js'].length / 1024).toFixed(0)} KiB of JS)`);
}

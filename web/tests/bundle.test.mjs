// The committed bundle in crates/servolab-lab/assets/ is the build of web/'s sources: the
// recorded hash of the sources matches them, and (with node_modules) a fresh build in
// memory equals the committed files byte for byte.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const web = join(dirname(fileURLToPath(import.meta.url)), '..');

test('the committed bundle matches the sources', () => {
  const r = spawnSync(process.execPath, [join(web, 'build.mjs'), '--check'], { cwd: web, encoding: 'utf8' });
  assert.equal(r.status, 0, r.stderr + r.stdout);
});

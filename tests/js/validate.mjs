// SPDX-License-Identifier: MIT
// node validate.mjs FILE.glb|FILE.gltf: runs the Khronos glTF validator on
// FILE (and the buffers it names beside it); prints every message and exits
// with 1 unless there are zero errors and zero warnings.
import { readFile } from 'node:fs/promises';
import path from 'node:path';
import validator from 'gltf-validator';

const file = process.argv[2];
if (!file) {
  console.error('usage: node validate.mjs FILE.glb|FILE.gltf');
  process.exit(2);
}
const bytes = new Uint8Array(await readFile(file));
const report = await validator.validateBytes(bytes, {
  uri: path.basename(file),
  maxIssues: 0,
  externalResourceFunction: (uri) =>
    readFile(path.join(path.dirname(file), decodeURIComponent(uri))).then((b) => new Uint8Array(b)),
});
const issues = report.issues;
for (const m of issues.messages) {
  const kind = ['error', 'warning', 'info', 'hint'][m.severity];
  console.log(`${file}: ${kind}: ${m.code}: ${m.message} (${m.pointer ?? ''})`);
}
console.log(`${file}: ${issues.numErrors} errors, ${issues.numWarnings} warnings, ` +
            `${issues.numInfos} infos, ${issues.numHints} hints ` +
            `(validator ${report.validatorVersion})`);
process.exit(issues.numErrors === 0 && issues.numWarnings === 0 ? 0 : 1);

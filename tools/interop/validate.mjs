// Runs the Khronos glTF-Validator on each .gltf / .glb named on the command
// line (external .bin and PNG files read from beside it) and prints one line
// per file, then every error, warning and info it reported. Exits 1 when any
// file has an error or a warning, 2 when one cannot be validated at all.
//   node tools/interop/validate.mjs out/donut.glb out/donut.gltf
import fs from 'node:fs';
import path from 'node:path';
import validator from 'gltf-validator';

const severities = ['error', 'warning', 'info', 'hint'];

async function validate(file) {
  const report = await validator.validateBytes(new Uint8Array(fs.readFileSync(file)), {
    uri: path.basename(file),
    maxIssues: 100,
    externalResourceFunction: (uri) =>
      fs.promises.readFile(path.resolve(path.dirname(file), decodeURIComponent(uri))).then((b) => new Uint8Array(b)),
  });
  const issues = report.issues;
  console.log(`${file}: ${issues.numErrors} errors, ${issues.numWarnings} warnings, ${issues.numInfos} infos, ` +
              `${issues.numHints} hints (glTF-Validator ${report.validatorVersion})`);
  for (const m of issues.messages)
    console.log(`  ${severities[m.severity] ?? m.severity} ${m.code} at ${m.pointer ?? m.offset ?? ''}: ${m.message}`);
  return issues.numErrors === 0 && issues.numWarnings === 0;
}

let clean = true;
if (process.argv.length < 3) {
  console.error('usage: node validate.mjs FILE.gltf|FILE.glb ...');
  process.exit(2);
}
for (const file of process.argv.slice(2)) {
  try {
    clean = (await validate(file)) && clean;
  } catch (e) {
    console.error(`${file}: cannot be validated: ${e}`);
    process.exit(2);
  }
}
process.exit(clean ? 0 : 1);

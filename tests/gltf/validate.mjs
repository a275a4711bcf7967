// Runs the Khronos glTF Validator on each file given and prints one line per file:
//   <file>: <errors> errors, <warnings> warnings, <infos> infos, <hints> hints
// followed by every error and warning (code, pointer, message). Exit status 1 when any file has an
// error or a warning, or cannot be read; 0 otherwise.
//   node tests/gltf/validate.mjs FILE.glb|FILE.gltf...
import { readFile } from 'node:fs/promises';
import path from 'node:path';
import validator from 'gltf-validator';

let failed = false;
for (const file of process.argv.slice(2)) {
  try {
    const bytes = new Uint8Array(await readFile(file));
    const report = await validator.validateBytes(bytes, {
      uri: path.basename(file),
      maxIssues: 0,
      externalResourceFunction: (uri) =>
        readFile(path.join(path.dirname(file), decodeURIComponent(uri))).then((b) => new Uint8Array(b)),
    });
    const i = report.issues;
    console.log(`${file}: ${i.numErrors} errors, ${i.numWarnings} warnings, ${i.numInfos} infos, ${i.numHints} hints`);
    for (const m of i.messages) {
      if (m.severity <= 1) console.log(`  ${m.severity === 0 ? 'error' : 'warning'} ${m.code} at ${m.pointer ?? '-'}: ${m.message}`);
    }
    if (i.numErrors > 0 || i.numWarnings > 0) failed = true;
  } catch (error) {
    console.log(`${file}: cannot validate: ${error.message ?? error}`);
    failed = true;
  }
}
process.exit(failed ? 1 : 0);

// Runs the Khronos glTF validator over files: node tools/gltf-validator/validate.mjs FILE...
// Prints "FILE: N errors, M warnings" for each file, then its error messages; exits 1 if any file
// has an error (or cannot be read or parsed at all), 2 on a usage error. External buffers and
// images are loaded relative to the file, so a .gltf with a .bin beside it is checked whole.
import { readFile } from 'node:fs/promises';
import path from 'node:path';
import validator from 'gltf-validator';

const files = process.argv.slice(2);
if (files.length === 0) {
  console.error('usage: node tools/gltf-validator/validate.mjs FILE...');
  process.exit(2);
}

const ERROR = 0;  // severity codes in the report: 0 error, 1 warning, 2 info, 3 hint

async function validateFile(file) {
  let bytes;
  try {
    bytes = new Uint8Array(await readFile(file));
  } catch (error) {
    return { errors: 1, warnings: 0, messages: [`cannot read file: ${error.message}`] };
  }
  try {
    const report = await validator.validateBytes(bytes, {
      uri: path.basename(file),
      maxIssues: 0,  // unlimited: a truncated list would hide errors
      writeTimestamp: false,
      externalResourceFunction: async (uri) =>
        new Uint8Array(await readFile(path.resolve(path.dirname(file), decodeURIComponent(uri)))),
    });
    const messages = report.issues.messages
      .filter((issue) => issue.severity === ERROR)
      .map((issue) => `${issue.code}: ${issue.message}${issue.pointer ? ` (${issue.pointer})` : ''}`);
    return { errors: report.issues.numErrors, warnings: report.issues.numWarnings, messages };
  } catch (error) {
    // The validator rejects input it cannot even recognise as glTF or GLB.
    return { errors: 1, warnings: 0, messages: [`not a glTF asset: ${error}`] };
  }
}

let failed = false;
for (const file of files) {
  const result = await validateFile(file);
  console.log(`${file}: ${result.errors} errors, ${result.warnings} warnings`);
  for (const message of result.messages) console.log(`  ${message}`);
  if (result.errors > 0) failed = true;
}
process.exit(failed ? 1 : 0);

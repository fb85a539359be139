// Validates glTF files with the Khronos glTF-Validator and prints one JSON line per file:
// {"file", "errors", "warnings", "infos", "messages"}. Exits 1 if any file has an error or
// a warning. Usage: node validate.mjs FILE.glb|FILE.gltf ...
import { readFile } from "node:fs/promises";
import path from "node:path";
import validator from "gltf-validator";

let bad = false;
for (const file of process.argv.slice(2)) {
  const data = new Uint8Array(await readFile(file));
  const dir = path.dirname(file);
  const report = await validator.validateBytes(data, {
    uri: file,
    maxIssues: 100,
    externalResourceFunction: async (uri) =>
      new Uint8Array(await readFile(path.join(dir, decodeURIComponent(uri)))),
  });
  const i = report.issues;
  const messages = i.messages
    .filter((m) => m.severity <= (process.env.VERBOSE ? 3 : 1))
    .map((m) => `${m.code} ${m.pointer ?? ""}: ${m.message}`);
  console.log(JSON.stringify({ file, errors: i.numErrors, warnings: i.numWarnings, infos: i.numInfos, messages }));
  if (i.numErrors > 0 || i.numWarnings > 0) bad = true;
}
process.exit(bad ? 1 : 0);

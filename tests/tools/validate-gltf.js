// Validates a .glb or .gltf with the Khronos glTF-Validator (npm package gltf-validator).
// Prints the issue counts as JSON; exits 1 when there are errors, 2 when it cannot run.
//   node tests/tools/validate-gltf.js FILE
const fs = require('fs');
const path = require('path');
let validator;
try {
  validator = require(path.join(__dirname, '../../build/tools/node_modules/gltf-validator'));
} catch (e) {
  console.error('gltf-validator is not installed (scripts/install-tools.sh)');
  process.exit(2);
}
const file = process.argv[2];
const data = new Uint8Array(fs.readFileSync(file));
validator
  .validateBytes(data, {
    uri: path.basename(file),
    externalResourceFunction: (uri) =>
      new Promise((resolve, reject) => {
        fs.readFile(path.join(path.dirname(file), decodeURIComponent(uri)), (err, d) => (err ? reject(err) : resolve(new Uint8Array(d))));
      }),
  })
  .then((report) => {
    const i = report.issues;
    const first = i.messages.filter((m) => m.severity === 0).slice(0, 3).map((m) => `${m.code} ${m.pointer || ''}: ${m.message}`);
    console.log(JSON.stringify({errors: i.numErrors, warnings: i.numWarnings, infos: i.numInfos, firstErrors: first}));
    process.exit(i.numErrors ? 1 : 0);
  })
  .catch((e) => {
    console.error(String(e));
    process.exit(2);
  });

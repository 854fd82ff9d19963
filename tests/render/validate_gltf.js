// Validates binary glTF files with the Khronos glTF validator (the npm package gltf-validator, its validateBytes
// API): prints each file's counts of errors, warnings, infos and hints and every message, and exits 1 if any file
// has an error, 2 if a file cannot be read or validated.
// usage: node validate_gltf.js NODE_MODULES_DIR FILE.glb...
'use strict';
const fs = require('fs');
const path = require('path');

const [modules, ...files] = process.argv.slice(2);
if (!modules || files.length === 0) {
  console.error('usage: node validate_gltf.js NODE_MODULES_DIR FILE.glb...');
  process.exit(2);
}
const validator = require(path.join(path.resolve(modules), 'gltf-validator'));
const severities = ['error', 'warning', 'info', 'hint'];

(async () => {
  let errors = 0;
  for (const file of files) {
    let report;
    try {
      report = await validator.validateBytes(new Uint8Array(fs.readFileSync(file)), {uri: file, maxIssues: 200});
    } catch (e) {
      console.error(`${file}: cannot be validated: ${e}`);
      process.exit(2);
    }
    const i = report.issues;
    console.log(`${file}: ${i.numErrors} errors, ${i.numWarnings} warnings, ${i.numInfos} infos, ${i.numHints} hints` +
                ` (${report.validatorVersion})`);
    for (const m of i.messages)
      console.log(`  ${severities[m.severity] || m.severity} ${m.code} ${m.pointer || ''}: ${m.message}`);
    errors += i.numErrors;
  }
  process.exit(errors > 0 ? 1 : 0);
})();

#!/usr/bin/env node
// Validates one .gltf or .glb file with the Khronos glTF validator (npm package gltf-validator,
// installed in tests/tools/node_modules by scripts/kosei.sh) and prints the report summary as
// JSON on stdout:
//   {"file", "validatorVersion", "numErrors", "numWarnings", "numInfos", "numHints",
//    "issues": [{"code", "severity", "pointer", "message"}, ...]}
// Exit status: 0 when there is no error and no warning, 1 when there is any, 2 on bad usage or
// an unreadable file, 3 when the validator package is not installed.
'use strict';

const fs = require('fs');
const path = require('path');

const severityNames = ['error', 'warning', 'info', 'hint'];

function main() {
  if (process.argv.length !== 3) {
    process.stderr.write('usage: validate_gltf.js FILE.gltf|FILE.glb\n');
    process.exit(2);
  }
  let validator;
  try {
    validator = require('gltf-validator');
  } catch (e) {
    process.stderr.write('gltf-validator is not installed (run npm ci in tests/tools)\n');
    process.exit(3);
  }
  const file = path.resolve(process.argv[2]);
  let bytes;
  try {
    bytes = fs.readFileSync(file);
  } catch (e) {
    process.stderr.write(`${file}: ${e.message}\n`);
    process.exit(2);
  }
  const options = {
    uri: path.basename(file),
    maxIssues: 0,
    writeTimestamp: false,
    externalResourceFunction: (uri) =>
      fs.promises.readFile(path.resolve(path.dirname(file), decodeURIComponent(uri))),
  };
  validator.validateBytes(new Uint8Array(bytes), options).then(
      (report) => {
        const summary = {
          file,
          validatorVersion: report.validatorVersion,
          numErrors: report.issues.numErrors,
          numWarnings: report.issues.numWarnings,
          numInfos: report.issues.numInfos,
          numHints: report.issues.numHints,
          issues: report.issues.messages.slice(0, 50).map((m) => ({
                                                            code: m.code,
                                                            severity: severityNames[m.severity],
                                                            pointer: m.pointer,
                                                            message: m.message,
                                                          })),
        };
        process.stdout.write(JSON.stringify(summary) + '\n');
        process.exit(summary.numErrors > 0 || summary.numWarnings > 0 ? 1 : 0);
      },
      (error) => {
        process.stderr.write(`${file}: validator failed: ${error}\n`);
        process.exit(1);
      });
}

main();

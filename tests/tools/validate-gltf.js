// SPDX-License-Identifier: GPL-3.0-or-later
// Validates glTF 2.0 files (.glb, or .gltf with external buffers) with the Khronos validator.
// Usage: node validate-gltf.js FILE...
// Prints one summary line per file (numErrors/numWarnings/numInfos) and every error and
// warning; exits 1 when any file has errors, 2 when a file cannot be read or the
// validator is not installed (run `npm ci` in this directory first).
'use strict';

const fs = require('fs');
const path = require('path');

let validator;
try {
    validator = require('gltf-validator');
} catch (e) {
    console.error('validate-gltf: the gltf-validator package is missing; run ' +
                  `"npm ci --prefix ${__dirname}" first (${e.message})`);
    process.exit(2);
}

async function validateFile(file) {
    const bytes = fs.readFileSync(file);
    const directory = path.dirname(file);
    const report = await validator.validateBytes(new Uint8Array(bytes), {
        uri: path.basename(file),
        // Buffers and images of a .gltf are resolved beside the file.
        externalResourceFunction: (uri) => new Promise((resolve, reject) => {
            const resource = path.resolve(directory, decodeURIComponent(uri));
            fs.readFile(resource, (error, data) => {
                if (error) reject(error.toString());
                else resolve(new Uint8Array(data));
            });
        }),
    });
    const issues = report.issues;
    console.log(`${file}: numErrors=${issues.numErrors} numWarnings=${issues.numWarnings} ` +
                `numInfos=${issues.numInfos} numHints=${issues.numHints}`);
    for (const message of issues.messages) {
        // Severity 0 = error, 1 = warning, 2 = info, 3 = hint.
        if (message.severity > 1) continue;
        const kind = message.severity === 0 ? 'error' : 'warning';
        console.log(`  ${kind} ${message.code} at ${message.pointer || '/'}: ${message.message}`);
    }
    return issues.numErrors;
}

async function main() {
    const files = process.argv.slice(2);
    if (files.length === 0) {
        console.error('usage: node validate-gltf.js FILE.glb|FILE.gltf...');
        process.exit(2);
    }
    let failed = false;
    for (const file of files) {
        try {
            if (await validateFile(file) > 0) failed = true;
        } catch (e) {
            console.error(`${file}: cannot validate: ${e}`);
            process.exit(2);
        }
    }
    process.exit(failed ? 1 : 0);
}

main();

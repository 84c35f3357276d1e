// The Khronos glTF validator over .glb files: node validate.js VALIDATOR_MODULE FILE...
const fs = require("fs");
const validator = require(process.argv[2]);
(async () => {
  let bad = 0;
  for (const file of process.argv.slice(3)) {
    const report = await validator.validateBytes(new Uint8Array(fs.readFileSync(file)));
    console.log(`${file}: ${report.issues.numErrors} errors, ${report.issues.numWarnings} warnings`);
    for (const m of report.issues.messages) if (m.severity === 0) console.log(`  ${m.code} ${m.pointer || ""} ${m.message}`);
    if (report.issues.numErrors > 0) bad++;
  }
  process.exit(bad ? 1 : 0);
})();

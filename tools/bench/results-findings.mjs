// Prints what a set of fit reports shows against the quality targets (targets.mjs): how many meet
// every one, and which case misses which, with its figures. Used by tools/bench-results.
// Usage: node results-findings.mjs REPORT.json...
import { readFileSync, existsSync } from "node:fs";
import { misses, ontoPrimitive } from "./targets.mjs";

const files = process.argv.slice(2);
const failed = [];
let good = 0;
for (const file of files) {
  const name = file.replace(/^.*\//, "").replace(/\.json$/, "");
  if (!existsSync(file)) {
    failed.push(`${name}: no report (the fit failed)`);
    continue;
  }
  const r = JSON.parse(readFileSync(file, "utf8"));
  const q = r.quality;
  const missed = misses(q, { onPrimitive: ontoPrimitive(r) });
  if (missed.length === 0) {
    ++good;
    continue;
  }
  const figures = {
    flipped: `${q.flipped_faces} flipped`,
    crossing: `${q.self_intersecting_pairs} crossing pairs`,
    degenerate: `${q.degenerate_faces} degenerate`,
    coverage: `coverage ${(100 * q.coverage).toFixed(2)} %`,
    p95: `p95 ${q.output_to_target.p95_percent.toFixed(3)} %`,
    max: `max ${q.output_to_target.max_percent.toFixed(2)} %`,
  };
  failed.push(`${name} (seed ${r.seed}): ${missed.map((m) => figures[m]).join(", ")}`);
}
console.log(`**Against the targets:** ${good} of ${files.length} fits meet every one.${failed.length ? " The others:" : ""}`);
if (failed.length) {
  console.log("");
  for (const line of failed) console.log(`- ${line}`);
}

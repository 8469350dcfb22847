// Prints a markdown table of fit reports (sdm fit --report): one row per report, with its seed
// and, for --method sdm onto a mesh, the bad faces each attempt of the finish left.
import { readFileSync, existsSync } from "node:fs";

const rows = [];
for (const file of process.argv.slice(2)) {
  if (!existsSync(file)) {
    rows.push(`| ${file} | failed | | | | | | | | | | |`);
    continue;
  }
  const r = JSON.parse(readFileSync(file, "utf8"));
  const q = r.quality;
  const name = file.replace(/^.*\//, "").replace(/\.json$/, "");
  const attempts = r.finish && r.finish.attempts ? r.finish.attempts.bad_faces.join(", ") : "-";
  rows.push(
    `| ${name} | ${r.method} | ${r.seed} | ${q.flipped_faces} | ${q.self_intersecting_pairs} | ${q.degenerate_faces} | ${(100 * q.coverage).toFixed(2)} % | ` +
      `${q.output_to_target.p95_percent.toFixed(3)} % | ${q.output_to_target.max_percent.toFixed(2)} % | ` +
      `${attempts} | ${r.wall_seconds.toFixed(1)} s | ${r.peak_memory_mb.toFixed(0)} MB |`,
  );
}
console.log("| case | method | seed | flipped | self-intersecting pairs | degenerate | coverage | p95 out->target | max out->target | attempts (bad faces) | time | peak memory |");
console.log("| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | --- | ---: | ---: |");
for (const row of rows) console.log(row);

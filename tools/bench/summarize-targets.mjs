// Prints a markdown table of fit reports onto prepared targets (tools/bench-targets): quality
// against the data, how the proxy was made, the preparation's time and the whole fit's.
import { readFileSync, existsSync } from "node:fs";

console.log("| case | proxy | flipped | crossing pairs | coverage of data | p95 out->data | max out->data | vertices over no data | preparation | total | peak memory |");
console.log("| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |");
for (const file of process.argv.slice(2)) {
  const name = file.replace(/^.*\//, "").replace(/\.json$/, "");
  if (!existsSync(file)) {
    console.log(`| ${name} | failed | | | | | | | | | |`);
    continue;
  }
  const r = JSON.parse(readFileSync(file, "utf8"));
  const q = r.quality;
  const prep = r.inputs.target.preparation;
  const proxy = prep ? `${prep.proxy.source}${prep.proxy.simplified ? ", simplified" : ""} (${prep.proxy.vertices} v)` : "-";
  console.log(
    `| ${name} | ${proxy} | ${q.flipped_faces} | ${q.self_intersecting_pairs} | ${(100 * q.coverage).toFixed(2)} % | ` +
      `${q.output_to_target.p95_percent.toFixed(3)} % | ${q.output_to_target.max_percent.toFixed(2)} % | ` +
      `${q.vertices_without_data ?? "-"} | ${prep ? prep.seconds.toFixed(1) + " s" : "-"} | ${r.wall_seconds.toFixed(1)} s | ` +
      `${r.peak_memory_mb.toFixed(0)} MB |`,
  );
}

// Writes docs/corpus.md from the corpus benchmark's fit reports (tools/bench-corpus): a stamp, the
// summary against the corpus targets, one row per case and seed, and the cases onto a target that
// crosses itself again with --finish-sparse-at-crossings.
// Usage: node summarize-corpus.mjs STAMP MACHINE REPORT.json... [--sparse REPORT.json...]
import { readFileSync, existsSync } from "node:fs";
import { misses } from "./targets.mjs";

// The corpus issue's targets on top of the fit issue's (targets.mjs), in the reports' units.
const goal = { caseSeconds: 60, medianL5Seconds: 4, cowL4Seconds: 5, bunnySphereSeconds: 3, share: 0.98 };

const [stamp, machine, ...args] = process.argv.slice(2);
const split = args.indexOf("--sparse");
const files = split < 0 ? args : args.slice(0, split);
const sparseFiles = split < 0 ? [] : args.slice(split + 1);

function kindOf(name) {
  if (name.startsWith("sphere4-")) return "sphere:L4 -> mesh";
  if (name.startsWith("sphere5-")) return "sphere:L5 -> mesh";
  if (name.endsWith("-sphere")) return "mesh -> sphere";
  return "mesh -> mesh";
}

const rowOf = (file) => {
  const m = file.match(/([^/]*)-seed(\d+)\.json$/);
  const name = m[1];
  const row = { name, seed: Number(m[2]), kind: kindOf(name) };
  if (existsSync(`${file}.timeout`)) return { ...row, status: "timeout", seconds: Number(readFileSync(`${file}.timeout`, "utf8")), misses: ["timeout"] };
  if (!existsSync(file)) return { ...row, status: "failed", seconds: NaN, misses: ["failed"] };
  const r = JSON.parse(readFileSync(file, "utf8"));
  return { ...row, status: "ok", seconds: r.wall_seconds, memory: r.peak_memory_mb, q: r.quality, crossings: r.finish?.target_crossings, misses: misses(r.quality, { onPrimitive: row.kind === "mesh -> sphere" }) };
};
const rows = files.map(rowOf);
const sparseRows = sparseFiles.map(rowOf);

const median = (xs) => {
  const s = [...xs].sort((a, b) => a - b);
  return s.length === 0 ? NaN : s.length % 2 ? s[(s.length - 1) / 2] : (s[s.length / 2 - 1] + s[s.length / 2]) / 2;
};
const seconds = (rs) => rs.map((r) => r.seconds).filter((s) => !Number.isNaN(s));
const fmt = (s) => (Number.isNaN(s) || s === -Infinity ? "-" : `${s.toFixed(1)} s`);
const verdict = (ok, ran = true) => (!ran ? "not run" : ok ? "met" : "**missed**");
const worst = (rs) => rs.reduce((w, r) => (r.seconds > (w?.seconds ?? -Infinity) ? r : w), undefined);
const label = (r) => (r ? `${r.name} seed ${r.seed}${r.status === "timeout" ? " (stopped at the cap)" : ""}` : "-");

const good = rows.filter((r) => r.misses.length === 0).length;
const share = rows.length ? good / rows.length : 0;
const l5 = rows.filter((r) => r.kind === "sphere:L5 -> mesh");
const pairs = rows.filter((r) => r.kind === "mesh -> mesh");
const cowL4 = rows.filter((r) => r.name === "sphere4-cow-off");
const bunnySphere = rows.filter((r) => r.name === "bunny00-off-sphere");
const worstAll = worst(rows);
const worstPair = worst(pairs);
const seedList = [...new Set(rows.map((r) => r.seed))].join(", ");

const lines = [];
lines.push("# The corpus benchmark");
lines.push("");
lines.push(`Written by \`${stamp}\` on ${machine}. Rerun it to refresh this page; do not edit it by hand.`);
lines.push("");
lines.push("Cases: every mesh of CGAL's data set that `sdm info --role template` accepts, as the target of sphere:L4 and sphere:L5 and projected onto the sphere, and ten mesh -> mesh pairs among the quadrupeds and figures; each with " + `seeds ${seedList}. ` + "A fit onto a mesh meets its targets with 0 flipped faces, 0 crossing pairs, coverage >= 99.5 %, p95 <= 0.3 % and max <= 2 % of the target's diagonal (output to target); a fit onto the sphere with 0 flipped, 0 crossing and 0 degenerate faces. A fit stopped at the time cap counts as a miss.");
lines.push("");
lines.push("## Summary");
lines.push("");
lines.push("| target | goal | measured | |");
lines.push("| --- | --- | --- | --- |");
lines.push(`| cases and seeds meeting every quality target | >= ${100 * goal.share} % | ${good} of ${rows.length} (${(100 * share).toFixed(1)} %) | ${verdict(share >= goal.share)} |`);
lines.push(`| median sphere:L5 fit | <= ${goal.medianL5Seconds} s | ${fmt(median(seconds(l5)))} | ${verdict(median(seconds(l5)) <= goal.medianL5Seconds, l5.length > 0)} |`);
lines.push(`| worst case | <= ${goal.caseSeconds} s | ${fmt(worstAll?.seconds ?? NaN)}: ${label(worstAll)} | ${verdict(rows.every((r) => r.status !== "timeout" && r.seconds <= goal.caseSeconds))} |`);
lines.push(`| worst mesh -> mesh pair | <= ${goal.caseSeconds} s | ${fmt(worstPair?.seconds ?? NaN)}: ${label(worstPair)} | ${verdict(pairs.every((r) => r.status === "ok" && r.seconds <= goal.caseSeconds), pairs.length > 0)} |`);
lines.push(`| sphere:L4 -> cow, every seed | <= ${goal.cowL4Seconds} s | ${cowL4.map((r) => fmt(r.seconds)).join(", ") || "-"} | ${verdict(cowL4.every((r) => r.seconds <= goal.cowL4Seconds), cowL4.length > 0)} |`);
lines.push(`| bunny00 -> sphere | <= ${goal.bunnySphereSeconds} s | ${bunnySphere.map((r) => fmt(r.seconds)).join(", ") || "-"} | ${verdict(bunnySphere.every((r) => r.seconds <= goal.bunnySphereSeconds), bunnySphere.length > 0)} |`);
lines.push(`| median of all cases | | ${fmt(median(seconds(rows)))} | |`);
lines.push("");
for (const kind of ["sphere:L4 -> mesh", "sphere:L5 -> mesh", "mesh -> sphere", "mesh -> mesh"]) {
  const rs = rows.filter((r) => r.kind === kind);
  if (rs.length === 0) continue;
  const ok = rs.filter((r) => r.misses.length === 0).length;
  lines.push(`- ${kind}: ${ok} of ${rs.length} meet every target; median ${fmt(median(seconds(rs)))}, worst ${fmt(worst(rs).seconds)} (${label(worst(rs))}).`);
}
const notFoldFree = rows.filter((r) => r.crossings);
const allThere = notFoldFree.filter((r) => r.crossings.bad_faces > 0 && r.crossings.bad_faces_there === r.crossings.bad_faces).length;
const someThere = notFoldFree.filter((r) => r.crossings.bad_faces_there > 0).length;
lines.push(`- Not fold-free: ${notFoldFree.length} cases; in ${allThere} of them every face left bad lies where the target crosses itself, in ${someThere} some do (the report's \`finish.target_crossings\`).`);
lines.push("");
lines.push("## Cases");
lines.push("");
lines.push("| case | kind | seed | flipped | crossing pairs | degenerate | coverage | p95 out->target | max out->target | bad faces where the target crosses itself | time | peak memory | misses |");
lines.push("| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | --- |");
for (const r of rows) {
  if (r.status !== "ok") {
    lines.push(`| ${r.name} | ${r.kind} | ${r.seed} | | | | | | | | ${r.status === "timeout" ? `> ${r.seconds} s` : "-"} | | ${r.status} |`);
    continue;
  }
  const q = r.q;
  lines.push(
    `| ${r.name} | ${r.kind} | ${r.seed} | ${q.flipped_faces} | ${q.self_intersecting_pairs} | ${q.degenerate_faces} | ${(100 * q.coverage).toFixed(2)} % | ` +
      `${q.output_to_target.p95_percent.toFixed(3)} % | ${q.output_to_target.max_percent.toFixed(2)} % | ` +
      `${r.crossings ? `${r.crossings.bad_faces_there} of ${r.crossings.bad_faces}` : "-"} | ${fmt(r.seconds)} | ${r.memory.toFixed(0)} MB | ${r.misses.join(", ") || "-"} |`,
  );
}
if (sparseRows.length > 0) {
  const key = (r) => `${r.name} ${r.seed}`;
  const byKey = new Map(rows.map((r) => [key(r), r]));
  const shown = (r) => (r.status !== "ok" ? r.status : `${r.q.flipped_faces} / ${r.q.self_intersecting_pairs}, ${fmt(r.seconds)}, ${r.misses.join(", ") || "met"}`);
  const metBefore = sparseRows.filter((r) => byKey.get(key(r))?.misses.length === 0).length;
  const metAfter = sparseRows.filter((r) => r.misses.length === 0).length;
  const withFlag = good - metBefore + metAfter;
  lines.push("");
  lines.push("## Targets that cross themselves, with --finish-sparse-at-crossings");
  lines.push("");
  lines.push(
    `The cases onto a mesh that crosses itself, again with \`--finish-sparse-at-crossings\` ([fitting.md](fitting.md#where-the-target-crosses-itself)): ${metBefore} of ${sparseRows.length} meet every target by default, ${metAfter} with the flag. ` +
      `With the flag on exactly these, ${withFlag} of ${rows.length} cases (${((100 * withFlag) / rows.length).toFixed(1)} %) would meet every target.`,
  );
  lines.push("");
  lines.push("| case | seed | default: flipped / crossing, time, misses | with the flag |");
  lines.push("| --- | ---: | --- | --- |");
  for (const r of sparseRows) {
    const before = byKey.get(key(r));
    lines.push(`| ${r.name} | ${r.seed} | ${before ? shown(before) : "-"} | ${shown(r)} |`);
  }
}
console.log(lines.join("\n"));

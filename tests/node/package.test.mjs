// The package as it would be published: `npm pack` of pkg/, installed from
// the tarball into a fresh folder with no network, imported from Node there,
// and compiled against by a TypeScript consumer with `tsc --strict`.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { execFileSync, spawnSync } from "node:child_process";
import fs from "node:fs";
import os from "node:os";
import path from "node:path";
import { fileURLToPath } from "node:url";

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "../..");
const PKG = path.join(ROOT, "pkg");
const TSC = path.join(ROOT, "node_modules", ".bin", "tsc");
const TYPES = path.join(ROOT, "tests", "node", "types");

let dir; // the fresh consumer folder
let packed; // npm pack's report

before(() => {
  dir = fs.mkdtempSync(path.join(os.tmpdir(), "flapline-pack-"));
  const out = execFileSync("npm", ["pack", "--json", "--pack-destination", dir], { cwd: PKG, encoding: "utf8" });
  packed = JSON.parse(out)[0];
  fs.writeFileSync(path.join(dir, "package.json"), JSON.stringify({ name: "consumer", private: true, type: "module" }));
  // --offline: the package has no dependencies, so nothing may be fetched.
  execFileSync("npm", ["install", "--offline", "--no-audit", "--no-fund", "--silent", `./${packed.filename}`], { cwd: dir, encoding: "utf8" });
});

after(() => {
  if (dir) fs.rmSync(dir, { recursive: true, force: true });
});

test("the tarball holds the entry points, types, wasm, its JS snippet, README and LICENSE, and nothing else", () => {
  // wasm-bindgen names the snippet's folder by a hash of the crate.
  const snippet = /^web\/snippets\/flapline-[0-9a-f]{16}\/inline0\.js$/;
  const all = packed.files.map((f) => f.path).sort();
  assert.equal(all.filter((f) => snippet.test(f)).length, 1, all.join(", "));
  const files = all.filter((f) => !snippet.test(f));
  assert.deepEqual(files, [
    "LICENSE",
    "README.md",
    "browser.js",
    "index.d.ts",
    "node.js",
    "package.json",
    "web/flapline.d.ts",
    "web/flapline.js",
    "web/flapline_bg.wasm",
    "web/flapline_bg.wasm.d.ts",
  ]);
  const installed = path.join(dir, "node_modules", "flapline");
  const license = fs.readFileSync(path.join(installed, "LICENSE"), "utf8");
  assert.match(license, /^MIT License\n\nCopyright \(c\) 2026 the flapline authors\n/);
  assert.equal(JSON.parse(fs.readFileSync(path.join(installed, "package.json"), "utf8")).license, "MIT");
  // The installed copy, not a link to pkg/.
  assert.ok(!fs.lstatSync(installed).isSymbolicLink());
});

test("Node imports the installed package by name, with no init call", () => {
  const script = `
    import { wingLoads, trim } from "flapline";
    const r = wingLoads({ aspectRatio: 8, rootTwist: 0.06 });
    const t = trim({ bird: { massKg: 0.355, wingSpanM: 0.67, wingAreaM2: 0.065 }, speed: 12 });
    console.log(JSON.stringify({ resolved: import.meta.resolve("flapline"), lift: r.lift, power: t.powerRequired }));`;
  const out = JSON.parse(execFileSync(process.execPath, ["--input-type=module", "-e", script], { cwd: dir, encoding: "utf8" }));
  assert.equal(fileURLToPath(out.resolved), path.join(fs.realpathSync(dir), "node_modules", "flapline", "node.js"));
  // Prandtl's elliptic wing, C_L = 2πα·A/(A+2), is twice one wing's lift
  // (1e-14: the lifting line reproduces it to rounding).
  assert.ok(Math.abs(2 * out.lift - (2 * Math.PI * 0.06 * 8) / 10) < 1e-14, `${out.lift}`);
  assert.ok(out.power > 0);
});

/** Run tsc --strict on one file in the consumer folder; returns { status, output }. */
function tsc(file) {
  fs.copyFileSync(path.join(TYPES, file), path.join(dir, file));
  // esnext: the generated classes declare [Symbol.dispose].
  const r = spawnSync(TSC, ["--strict", "--noEmit", "--module", "nodenext", "--moduleResolution", "nodenext", "--target", "esnext", file], { cwd: dir, encoding: "utf8" });
  return { status: r.status, output: `${r.stdout}${r.stderr}` };
}

test("tsc --strict accepts correct calls and flags every wrong one (@ts-expect-error)", () => {
  const r = tsc("consumer.ts");
  assert.equal(r.status, 0, r.output);
});

test("tsc --strict rejects a string aspect ratio", () => {
  const r = tsc("wrong.ts");
  assert.notEqual(r.status, 0, "wrong.ts compiled");
  assert.match(r.output, /wrong\.ts\(5,13\): error TS2322: Type 'string' is not assignable to type 'number'\./);
});

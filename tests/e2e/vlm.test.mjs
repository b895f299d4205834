// End-to-end tests of the page's "Check against VLM" section: a coarse
// lattice run in the Web Worker (progress, table, chart), the stale mark when
// the inputs change, cancelling a long run while the page stays responsive,
// and the lattice controls' range errors. Run `make www` first (or `make test-e2e`).
import { test } from "node:test";
import assert from "node:assert/strict";
import path from "node:path";
import { useBrowser, openPage, readouts, typeInto } from "./helpers.mjs";

/** The static server, Chromium and the output folder, for every test here. */
const env = useBrowser();

const COARSE = { nc: 2, ns: 8, steps: 12, cycles: 2 };

async function setLattice(page, lattice, geometry = "smallAmplitude") {
  for (const [id, v] of Object.entries(lattice)) await page.fill(`#vlm-${id}`, String(v));
  await page.selectOption("#vlm-geometry", geometry);
}

const status = (page) => page.textContent("#vlm-status");
const waitDone = (page, timeout = 30_000) =>
  page.waitForFunction(() => /^(Done|The VLM check failed)/.test(document.getElementById("vlm-status").textContent), null, { timeout });

test("a coarse VLM check runs in a worker: progress, a table of finite means with % differences, a chart", async () => {
  const { page, log } = await openPage(env.chrome.context, env.server);
  try {
    await page.locator("#vlm").scrollIntoViewIfNeeded();
    assert.match(await page.textContent("#vlm-case"), /level trim at v = \d+\.\d+ m\/s: A = \d/);
    assert.equal(await page.isDisabled("#vlm-run"), false);
    assert.equal(await page.isDisabled("#vlm-cancel"), true, "nothing to cancel yet");
    assert.equal(await page.evaluate(() => document.querySelector("#vlm-chart").classList.contains("is-empty")), true);
    await setLattice(page, COARSE);
    assert.match(await page.textContent("#vlm-cost"), /2 × 8 = 16 panels per wing, 24 time steps/);
    const blank = await page.evaluate(() => document.querySelector("#vlm-chart canvas")?.toDataURL() ?? "");
    await page.click("#vlm-run");
    await waitDone(page);
    assert.match(await status(page), /^Done in \d+\.\d+ s \(2 × 8 panels, 12 steps per cycle, 2 cycles, small-amplitude geometry\)/);
    // The progress bar moved: fractions from the worker, ending at 1.
    const fractions = await page.evaluate(() => window.__flaplineVlmProgress);
    assert.ok(fractions.length >= 2, `progress messages: ${fractions}`);
    assert.ok(fractions.some((f) => f > 0 && f < 1) || fractions.at(-1) === 1, `progress: ${fractions}`);
    assert.equal(fractions.at(-1), 1);
    assert.equal(await page.evaluate(() => document.getElementById("vlm-progress").value), 1);
    // The table: lift, thrust, power, efficiency; both closed forms (paper, corrected) and the VLM finite,
    // the differences of both in %, side by side.
    const rows = await page.evaluate(() =>
      [...document.querySelectorAll("#vlm-table tbody tr")].map((tr) => [...tr.children].map((c) => c.textContent.trim())),
    );
    assert.equal(rows.length, 4, JSON.stringify(rows));
    assert.deepEqual(rows.map((r) => r[0]), ["Mean lift [N]", "Mean thrust [N]", "Mean aerodynamic power [W]", "Propulsion efficiency η [–]"]);
    for (const [name, closed, corrected, vlm, diff, diffCorrected] of rows) {
      assert.ok(Number.isFinite(Number(closed)), `${name}: closed form ${closed}`);
      assert.ok(Number.isFinite(Number(corrected)), `${name}: corrected ${corrected}`);
      assert.ok(Number.isFinite(Number(vlm)), `${name}: VLM ${vlm}`);
      assert.match(diff, /^[+−]\d+\.\d %$/, `${name}: difference ${diff}`);
      assert.match(diffCorrected, /^[+−]\d+\.\d %$/, `${name}: corrected difference ${diffCorrected}`);
    }
    // The corrected lift is nearer the lattice's than the paper's (the finite-chord deficit).
    const lifts = rows[0].slice(1, 4).map(Number);
    assert.ok(Math.abs(lifts[1] - lifts[2]) < Math.abs(lifts[0] - lifts[2]), `lift paper, corrected, VLM: ${lifts}`);
    // The closed-form mean lift is the wingbeat chart's (both wings, N): about the weight in level flight.
    const lift = Number(rows[0][1]);
    assert.ok(Math.abs(lift - 0.355 * 9.80665) < 0.05 * 0.355 * 9.80665, `closed-form lift ${lift} N`);
    // The chart drew both histories.
    assert.equal(await page.evaluate(() => document.querySelector("#vlm-chart").classList.contains("is-empty")), false);
    const drawn = await page.evaluate(() => document.querySelector("#vlm-chart canvas").toDataURL());
    assert.notEqual(drawn, blank, "the chart was redrawn with data");
    const series = await page.evaluate(() => [...document.querySelectorAll("#vlm-chart .u-legend .u-series th")].map((t) => t.textContent.trim()));
    for (const s of ["Lift, closed form [N]", "Lift, VLM [N]", "Thrust, VLM [N]", "Power, VLM [W]"]) assert.ok(series.includes(s), `legend has ${s}: ${series}`);
    assert.equal(await page.isHidden("#vlm-stale"), true, "fresh result");
    assert.equal(await page.isDisabled("#vlm-cancel"), true);
    await page.screenshot({ path: path.join(env.out, "vlm.png"), fullPage: false });

    // Another input: the result is marked stale (not rerun).
    await typeInto(page, "v", 14);
    assert.equal(await page.isVisible("#vlm-stale"), true);
    assert.match(await page.textContent("#vlm-stale"), /Stale: the inputs have changed/);
    assert.equal(await page.evaluate(() => document.getElementById("vlm").classList.contains("is-stale")), true);
    assert.match(await status(page), /^Done/, "no automatic rerun");
    // Running again for the new case clears the mark.
    await page.click("#vlm-run");
    await waitDone(page);
    assert.equal(await page.isHidden("#vlm-stale"), true);
    assert.match(await page.textContent("#vlm-case"), /v = 14\.00 m\/s/);
    // A lattice change also makes it stale.
    await page.fill("#vlm-ns", "10");
    assert.equal(await page.isVisible("#vlm-stale"), true);
    assert.deepEqual(log.errors, []);
    assert.deepEqual(log.failed, []);
  } finally {
    await page.close();
  }
});

test("cancel stops a long VLM run; the page keeps responding while it runs", async () => {
  const { page, log } = await openPage(env.chrome.context, env.server);
  try {
    // The exact geometry on a fine lattice over 8 cycles: tens of seconds
    // (about 7 s at the default 8 × 40 panels and 4 cycles).
    await setLattice(page, { nc: 12, ns: 60, steps: 40, cycles: 8 }, "exact");
    assert.match(await page.textContent("#vlm-cost"), /exact geometry takes several seconds/);
    await page.click("#vlm-run");
    assert.equal(await page.isDisabled("#vlm-run"), true, "one run at a time");
    assert.equal(await page.isDisabled("#vlm-cancel"), false);
    await page.waitForFunction(() => window.__flaplineVlmProgress.length > 0, null, { timeout: 20_000 });
    assert.match(await status(page), /^Running|^Finishing/);
    // The main thread is free: an input recomputes at once.
    const before = await readouts(page);
    const t0 = Date.now();
    await typeInto(page, "m", 0.4);
    const after = await readouts(page);
    assert.notEqual(after["min-power-speed"], before["min-power-speed"]);
    assert.ok(Date.now() - t0 < 2000, `an input took ${Date.now() - t0} ms during the run`);
    const gaps = await page.evaluate(
      () =>
        new Promise((resolve) => {
          // The longest gap between 10 ms timers over half a second.
          let last = performance.now();
          let worst = 0;
          const id = setInterval(() => {
            const now = performance.now();
            worst = Math.max(worst, now - last);
            last = now;
          }, 10);
          setTimeout(() => {
            clearInterval(id);
            resolve(worst);
          }, 500);
        }),
    );
    assert.ok(gaps < 300, `the main thread was blocked for ${gaps} ms (the VLM takes tens of seconds: it runs in the worker)`);
    await page.click("#vlm-cancel");
    assert.match(await status(page), /^Cancelled after \d+\.\d s\./);
    assert.equal(await page.isDisabled("#vlm-run"), false);
    assert.equal(await page.isDisabled("#vlm-cancel"), true);
    assert.equal(await page.evaluate(() => document.getElementById("vlm-progress").value), 0);
    const n = await page.evaluate(() => window.__flaplineVlmProgress.length);
    await page.waitForTimeout(500);
    assert.equal(await page.evaluate(() => window.__flaplineVlmProgress.length), n, "no progress after the worker was terminated");
    assert.match(await page.textContent("#vlm-table"), /Not run yet/);
    // A new run after a cancel works (a new worker).
    await setLattice(page, COARSE);
    await page.click("#vlm-run");
    await waitDone(page);
    assert.match(await status(page), /^Done/);
    assert.deepEqual(log.errors, []);
  } finally {
    await page.close();
  }
});

test("lattice values out of range are refused beside their box", async () => {
  const { page, log } = await openPage(env.chrome.context, env.server);
  try {
    await page.fill("#vlm-nc", "0");
    assert.match(await page.textContent("#vlm-err-nc"), /A whole number from 1 to 64/);
    assert.equal(await page.getAttribute("#vlm-nc", "aria-invalid"), "true");
    assert.equal(await page.isDisabled("#vlm-run"), true);
    await page.fill("#vlm-nc", "2.5");
    assert.match(await page.textContent("#vlm-err-nc"), /whole number/);
    await page.fill("#vlm-nc", "2");
    assert.equal(await page.textContent("#vlm-err-nc"), "");
    await page.fill("#vlm-steps", "401");
    assert.match(await page.textContent("#vlm-err-steps"), /from 4 to 400/);
    assert.equal(await page.isDisabled("#vlm-run"), true);
    await page.fill("#vlm-steps", "12");
    assert.equal(await page.isDisabled("#vlm-run"), false);
    // No trimmed wingbeat (no level flight at this speed): nothing to check.
    await typeInto(page, "v", 2);
    assert.match(await page.textContent("#vlm-case"), /^Nothing to check: /);
    assert.equal(await page.isDisabled("#vlm-run"), true);
    assert.deepEqual(log.errors, []);
  } finally {
    await page.close();
  }
});

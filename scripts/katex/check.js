#!/usr/bin/env node
// Parses LaTeX math fragments with KaTeX in strict mode and reports every one it rejects.
//
// Input (standard input): a JSON array. Each element is either a string (the fragment, checked
// in the mode it needs: display mode for environments that KaTeX allows only there, such as
// align*, otherwise both inline and display mode) or an object
// {"name": "...", "tex": "...", "mode": "inline" | "display" | "auto"}.
//
// Output: one line "katex: N fragments, M checks, all accepted" and exit code 0, or, for each
// failure, the fragment's name, the mode, KaTeX's message and the fragment itself, then exit 1.
// Exit 2: the input is not such JSON. Exit 3: KaTeX is not installed (run scripts/test).
//
// KaTeX options: strict "error" (anything KaTeX would only warn about, such as a Unicode
// character in math mode or a comment at the end of a fragment, is an error), throwOnError true
// (no red error text in place of a failure), trust false (no \href, \includegraphics, …).
"use strict";

let katex;
try {
  katex = require("katex");
} catch (e) {
  process.stderr.write(
    "KaTeX is not installed in scripts/katex/node_modules: run scripts/test " +
      "(it runs `npm ci` in scripts/katex)\n",
  );
  process.exit(3);
}

// Environments that KaTeX parses only in display mode.
const DISPLAY_ONLY = /\\begin\{(align|alignat|gather|equation|multline|split|CD)\*?\}/;

function modesFor(tex, mode) {
  if (mode === "inline") return [false];
  if (mode === "display") return [true];
  return DISPLAY_ONLY.test(tex) ? [true] : [false, true];
}

function check(tex, displayMode) {
  const warnings = [];
  const warn = console.warn;
  // With strict "error" KaTeX throws instead of warning; anything still printed is a failure too.
  console.warn = (...args) => warnings.push(args.join(" "));
  try {
    katex.renderToString(tex, {
      displayMode,
      strict: "error",
      throwOnError: true,
      trust: false,
      output: "html",
    });
  } catch (e) {
    return e && e.message ? e.message : String(e);
  } finally {
    console.warn = warn;
  }
  return warnings.length ? "warning: " + warnings.join("; ") : null;
}

function main(input) {
  let items;
  try {
    items = JSON.parse(input);
  } catch (e) {
    process.stderr.write("katex check: the input is not JSON: " + e.message + "\n");
    process.exit(2);
  }
  if (!Array.isArray(items)) {
    process.stderr.write("katex check: the input is not a JSON array\n");
    process.exit(2);
  }
  const failures = [];
  const seen = new Map();
  let checks = 0;
  items.forEach((item, index) => {
    const fragment =
      typeof item === "string" ? { name: "#" + index, tex: item, mode: "auto" } : item;
    if (!fragment || typeof fragment.tex !== "string") {
      process.stderr.write("katex check: element " + index + " has no string tex\n");
      process.exit(2);
    }
    const name = fragment.name || "#" + index;
    for (const display of modesFor(fragment.tex, fragment.mode || "auto")) {
      checks += 1;
      // the same fragment often comes several times (under several options): parse it once
      const key = (display ? "D" : "I") + fragment.tex;
      if (!seen.has(key)) seen.set(key, check(fragment.tex, display));
      const error = seen.get(key);
      if (error !== null) {
        failures.push({ index, name, mode: display ? "display" : "inline", error, tex: fragment.tex });
      }
    }
  });
  if (failures.length === 0) {
    process.stdout.write(
      "katex " + katex.version + ": " + items.length + " fragments, " + checks +
        " checks, all accepted\n",
    );
    return;
  }
  for (const f of failures) {
    process.stdout.write(
      "KaTeX rejects " + f.name + " (" + f.mode + " mode): " + f.error + "\n  fragment: " +
        f.tex.replace(/\n/g, "\n            ") + "\n",
    );
  }
  const rejected = new Set(failures.map((f) => f.index)).size;
  process.stdout.write(
    "katex " + katex.version + ": " + rejected + " of " + items.length + " fragments rejected (" +
      failures.length + " of " + checks + " checks)\n",
  );
  process.exitCode = 1;
}

let input = "";
process.stdin.setEncoding("utf8");
process.stdin.on("data", (chunk) => (input += chunk));
process.stdin.on("end", () => main(input));

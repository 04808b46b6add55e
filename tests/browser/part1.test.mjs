// Half of explorer.test.mjs's suites (its PARTS[0]), run by scripts/test.sh beside part2.test.mjs.
process.env.WVP_PART = '0';
await import('./explorer.test.mjs');

// The other half of explorer.test.mjs's suites (its PARTS[1]); see part1.test.mjs.
process.env.WVP_PART = '1';
await import('./explorer.test.mjs');

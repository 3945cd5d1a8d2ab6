// node merge.mjs ALL.json PART.json: replaces ALL's records that PART has (same platform, case,
// size) and adds the new ones, so a partial benchmark run keeps the rest of the table.
import { readFileSync, writeFileSync, existsSync } from 'node:fs';
const [allFile, partFile] = process.argv.slice(2);
const read = (f) => (existsSync(f) ? JSON.parse(readFileSync(f, 'utf8')) : []);
const key = (r) => `${r.platform}|${r.case}|${r.size}`;
const part = read(partFile);
const fresh = new Set(part.map(key));
const merged = [...read(allFile).filter((r) => !fresh.has(key(r))), ...part];
writeFileSync(allFile, JSON.stringify(merged, null, 1) + '\n');

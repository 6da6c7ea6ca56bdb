// The package as a user gets it: `npm pack` of examples/web/package, installed into a scratch
// project (no registry: the tarball only). Each test file that needs it makes its own.
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readdirSync, writeFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { here } from './modules.mjs';

/** Packs the package and installs it into a new scratch project; returns the project's path and a cleanup. */
export function scratchProject() {
  const dir = mkdtempSync(join(tmpdir(), 'lightcore-npm-'));
  const npm = (args, cwd) => execFileSync('npm', [...args, '--no-audit', '--no-fund', '--loglevel=error'], { cwd, encoding: 'utf8' });
  npm(['pack', '--pack-destination', dir], here('../package'));
  const tarball = readdirSync(dir).find((f) => f.endsWith('.tgz'));
  const project = join(dir, 'project');
  execFileSync('mkdir', ['-p', project]);
  writeFileSync(join(project, 'package.json'), JSON.stringify({ name: 'scratch', private: true, type: 'module' }));
  npm(['install', '--offline', join(dir, tarball)], project);
  return { project, tarball: join(dir, tarball), cleanup: () => rmSync(dir, { recursive: true, force: true }) };
}

import '../src/index';
import { BUNDLE_URL } from '../playground/snippet';
import { byId, reportStatus, showCode } from './docs-page';

// Getting started: the embed and npm lines, and the first result, live from the very markup shown.

// The bundle of this very version: a page that pins it keeps working when a new one is published.
const EMBED = `<script type="module" src="${BUNDLE_URL}"></script>

<planar-mirror camera-controls style="width: 640px; height: 400px"></planar-mirror>`;

const NPM = `npm install planar-mirror

// in your module: defines <planar-mirror> and <mirror-surface> (and exports their types)
import { type PlanarMirrorElement } from 'planar-mirror';
// the scene objects, the loaders, the renderer and the math
import { Box, loadOBJ, type SceneObject } from 'planar-mirror/core';`;

const FIRST = `<planar-mirror src="../models/vase.glb" alt="A vase on a mirror floor" camera-controls
  camera-orbit="30deg 75deg 105%" environment-image="neutral" style="width: 320px; height: 200px">
  <mirror-surface plane="1 0 0 4" size="8 4" center="-4 2 0" up="0 1 0" alpha="0.3"></mirror-surface>
  <p>Your browser has no WebGL2: a vase standing on a mirror floor, by a mirror wall.</p>
</planar-mirror>`;

showCode('embed-code', EMBED);
showCode('npm-code', NPM);
showCode('first-code', FIRST);

const host = byId('first-result');
host.innerHTML = FIRST;
reportStatus(host.querySelector('planar-mirror')!, byId('first-status'));

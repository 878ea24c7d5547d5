import { MAX_CAMERA_DISTANCE, MAX_MIRROR_SIZE } from '../limits.js';
import type { AttributeDoc } from './attribute-spec.js';
import { LIGHT_DOCS } from './attribute-docs-light.js';

// The prose of every attribute of the table (attribute-table.ts), by name: its property's type
// as TypeScript text, a one-line summary and the whole meaning. Kept apart from the rows so
// the element's bundle does not carry the documentation; custom-elements.json, the README's
// table, the framework types and the playground's hints are made from it, and a unit test
// checks that every row has its prose.

export const ATTRIBUTE_DOCS: Readonly<Record<string, AttributeDoc>> = Object.freeze({
  'plane': {
    type: '[number, number, number, number] | null',
    summary: 'a b c d: a·x + b·y + c·z + d = 0, normal to the reflecting side; none: no floor mirror',
    doc: "the mirror's plane `a b c d` (`ax + by + cz + d = 0`, normal towards the reflecting side; commas or spaces). On `<planar-mirror>` also `none`: the stage has no mirror of its own (only its `<mirror-surface>` children and script mirrors; the teapot preset or the `src` model then stands on an opaque floor, unless `floor=\"none\"`, and `element.plane` reads `null`)",
  },
  'size': {
    type: '[number, number]',
    summary: 'width height of the mirror quad',
    doc: `the mirror's width and height, centred on \`center\`; each above 0 and at most ${MAX_MIRROR_SIZE} (\`MAX_MIRROR_SIZE\`: larger quads break in float32 on the GPU, so they are refused with a warning)`,
  },
  'alpha': {
    type: 'number',
    summary: 'surface opacity: 0 perfect mirror, 1 opaque',
    doc: "opacity of the mirror's surface over its reflection, 0..1: 0 a perfect mirror, 1 opaque",
  },
  'clipping': {
    type: "'oblique' | 'discard' | 'none'",
    summary: 'keeping what is behind the mirror out of it',
    doc: "`oblique` (Lengyel's near plane), `discard` (fragments behind the plane dropped in the shader: exact, slower), `none` (shows the artefact)",
  },
  'up': {
    type: '[number, number, number] | null',
    summary: 'the quad’s up edge (empty: +Y, or −Z for floors)',
    doc: "the mirror quad's up direction `x y z`; unset: world +Y (world −Z for floors and ceilings)",
  },
  'center': {
    type: '[number, number, number] | null',
    summary: 'x y z the quad is centred on, projected onto the plane (empty: nearest the origin)',
    doc: 'the point `x y z` the mirror quad is centred on, projected onto the plane (so a point slightly off it works); e.g. `plane="1 0 0 4" size="8 4" center="-4 2 0"` is a wall standing on the floor. Unset: the plane\'s point nearest the origin',
  },
  'fresnel': {
    type: 'boolean',
    summary: 'more opaque towards grazing angles',
    doc: "a boolean attribute: present, the surface's opacity rises towards grazing angles",
  },
  'roughness': {
    type: 'number',
    summary: 'a polished, not perfect, mirror: 0 sharp .. 1 very blurred',
    doc: 'how rough the mirror is, 0..1: 0 a perfect mirror; above 0 the reflection is blurred, sharp where an object touches the mirror and softer the farther it is from it (a cone of rough reflections, see "Glossy mirrors")',
  },
  'shape': {
    type: "'rectangle' | 'ellipse' | 'polygon'",
    summary: 'the outline: the size rectangle, its inscribed ellipse, or the points polygon',
    doc: "the mirror's outline: `rectangle` (`size`), `ellipse` (inscribed in `size`; its segments, 16 to 4096, follow its size on screen so the edge stays within a quarter pixel) or `polygon` (`points`)",
  },
  'points': {
    type: '[number, number][] | null',
    summary: 'polygon corners x y, x y, … in the mirror’s frame',
    doc: "the polygon's corners `x y, x y, …` (3 to 1024) in the mirror's own frame: x along its right edge, y along `up`, from its centre; either winding, not crossing itself (concave outlines such as an arch are triangulated by ear clipping). Used with `shape=\"polygon\"`; unset: the `size` rectangle",
  },
  'masking': {
    type: "'stencil' | 'none'",
    summary: 'stencil keeps reflections inside their mirror',
    doc: '`stencil` or `none` (the reflection leaks outside the mirror, as in the method\'s stage 2)',
  },
  'recursion': {
    type: 'number',
    summary: 'mirrors seen in mirrors, levels deep',
    doc: 'bounces drawn; 2 or more shows mirrors inside mirrors (stencil counting); a mirror seen past the last bounce is a plain panel of its colour. Clamped, with a warning, to 8: the 8-bit stencil could count to 255, but each level redraws the scene once per visible mirror',
  },
  'disable-shadows': {
    type: 'boolean',
    summary: 'no shadow mapping',
    doc: 'a boolean attribute: present, shadow mapping is off (no shadow pass)',
  },
  'antialias': {
    type: 'string',
    summary: 'auto, off, or samples per pixel',
    doc: "multisample antialiasing of the element's frame: `auto` (4 samples on a GPU, which resolves them for almost nothing; none on a software rasterizer such as SwiftShader, where 4 samples make a frame about half as costly again), `off`, or a number of samples (`2`, `4`, `8`, clamped to what the GPU has). The page's one WebGL context has none of its own: each element picks its own",
  },
  'shadow-map-size': {
    type: 'number',
    summary: 'shadow map texels per side',
    doc: "the shadow map's width and height in texels, a power of two from 128 to 4096",
  },
  'preset': {
    type: "'teapot' | 'none'",
    summary: 'the built-in teapot, or an empty stage',
    doc: 'the built-in scene, or `none` for an empty stage the page fills',
  },
  'src': {
    type: 'string | null',
    summary: 'a glTF model instead of the preset',
    doc: "the URL of a glTF 2.0 model (`.glb`, or `.gltf` with its files beside it) shown instead of the preset: it stands on the floor mirror (its lowest point on the plane), centred; unless the page set them, `camera-orbit`'s distance and `camera-target` frame it with its reflection, and the mirror's `size` becomes three times its footprint. A model too large to frame from 250 units (a quarter of the camera's reach: a CAD file in millimetres, one 1e6 units wide) is scaled down until it is (`element.model.scale` says by how much); one without extent (every vertex at one point) is refused with an `error`. Changing it swaps the model (the old load is aborted, as it is when the element leaves the page); removing it brings the preset back; `element.model` is the loaded model. A file that fails fires `error` (type `model`, with `url`) and keeps what was shown",
  },
  'floor': {
    type: "'auto' | 'none'",
    summary: 'auto: an opaque floor where there is no floor mirror; none: nothing under the model',
    doc: '`auto`: where the element has no mirror of its own (`plane="none"`) the teapot or the `src` model stands on an opaque grey floor; `none`: no such floor, so with `plane="none"` nothing is under the model, as model-viewer shows a bare model (and a `src` model is framed without a reflection). A floor mirror (`plane`) is not a floor: `floor` leaves it be',
  },
  ...LIGHT_DOCS,
  'paused': {
    type: 'boolean',
    summary: 'stop the clock',
    doc: "a boolean attribute: present, the element's clock stands still and nothing moves (a paused element whose camera and scene did not change draws nothing). Read back, as model-viewer's: true unless something plays, so also while a `src` model's animation is not playing (`play()` starts both, `pause()` stops both)",
  },
  'time': {
    type: 'number',
    summary: 'the clock in seconds (runs on unless paused)',
    doc: "the element's clock in seconds (with `paused`: an exact, repeatable frame). A playing animation advances with it (times `timeScale`), so `drawFrames` and a set `time` pose it exactly",
  },
  'variant-name': {
    type: 'string | null',
    summary: "the `src` model's material variant to show (empty: its own materials)",
    doc: "which of the `src` model's material variants (KHR_materials_variants, as model-viewer's attribute) its primitives wear; `element.availableVariants` lists them. Unset or empty, each primitive's own material. Only materials change (every variant's textures were read with the model), so the next frame shows it; a name the model lacks fires `error` and the variant shown stays",
  },
  'animation-name': {
    type: 'string | null',
    summary: "the `src` model's animation to play (empty: its first)",
    doc: "which of the `src` model's animations plays (`element.availableAnimations` lists them); unset or empty, its first. A name the model lacks fires `error` and the animation shown stays. Changed while playing, the new one fades in over `animation-crossfade-duration`",
  },
  'autoplay': {
    type: 'boolean',
    summary: "play the model's animation when it loads",
    doc: "a boolean attribute: the `src` model's animation plays as soon as the model is shown (repeating for ever), with the element's clock as it is (a `paused` element holds it until `play()`). Without it, the model stands in its rest pose until `play()` or `currentTime` is set",
  },
  'animation-crossfade-duration': {
    type: 'number',
    summary: 'milliseconds one animation fades into the next',
    doc: 'how long, in milliseconds of the clock (0 to 60000), a change of `animation-name` while playing blends the old pose into the new one (translations and scales linearly, rotations by slerp, morph weights linearly); 0 switches at once',
  },
  'camera-orbit': {
    type: '[number, number, number]',
    summary: "azimuth° elevation° distance, or model-viewer's 0deg 75deg 105%",
    doc: `where the camera is, in one of two forms told apart by units. Plain numbers: azimuth (degrees from +Z about +Y), elevation (degrees above the horizon, −89..89), distance (above 0, at most ${MAX_CAMERA_DISTANCE}; the controls zoom out as far). model-viewer's form, as soon as one term has a unit: theta (\`deg\` or \`rad\`; a bare number is radians), phi, the polar angle from straight above (elevation = 90° − phi, held within ±89°), radius (\`m\`, \`cm\`, \`mm\`, a bare number in metres, or \`%\` of the framed distance: the default, which frames the model and its reflection). Any term may be \`auto\` (the default's); missing terms are auto. The property reads [azimuth, elevation, distance] in degrees and units. Near and far planes follow the scene, its mirrors and their images. A change is shown at once; the controls' moves are eased (\`interpolation-decay\`)`,
  },
  'camera-target': {
    type: '[number, number, number]',
    summary: 'x y z the camera looks at (m, cm, mm or auto each)',
    doc: "the point `x y z` the camera orbits and looks at: numbers (units), or model-viewer's form with `m`, `cm`, `mm` and `auto` (the framed target's coordinate) per term",
  },
  'field-of-view': {
    type: 'number',
    summary: 'the vertical field of view: 30deg, 0.5rad, degrees, or auto (45°)',
    doc: 'the camera\'s vertical field of view, 1..170 degrees: `30deg`, `0.5rad`, a bare number of degrees, or `auto` (45°). A `src` model is framed for it. The property reads the degrees now (the controls may have zoomed it, within `min-field-of-view`..`max-field-of-view`)',
  },
  'min-field-of-view': {
    type: 'number | null',
    summary: 'the narrowest field of view the zoom reaches (auto: 25°)',
    doc: "the narrowest field of view zooming in reaches once the camera is at its least distance, as model-viewer zooms: an angle as `field-of-view` takes, or `auto` (25°, or the field of view when that is narrower). Reads null for auto",
  },
  'max-field-of-view': {
    type: 'number | null',
    summary: 'the widest field of view the zoom reaches (auto: the field of view)',
    doc: 'the widest field of view zooming out reaches once the camera is at its greatest distance: an angle, or `auto` (the field of view itself: zooming out widens nothing). Reads null for auto',
  },
  'camera-controls': {
    type: 'boolean',
    summary: 'drag, wheel, pinch, arrow keys, +/-',
    doc: 'a boolean attribute: orbit with mouse, touch and keyboard (see below). Without it the element takes no pointer, touch or wheel input: the page scrolls over it',
  },
  'disable-zoom': {
    type: 'boolean',
    summary: 'the wheel and pinch scroll the page instead of zooming',
    doc: 'a boolean attribute: with `camera-controls`, the wheel, pinch and `+`/`-` do not zoom (the wheel scrolls the page)',
  },
  'min-camera-orbit': {
    type: 'string',
    summary: 'the least azimuth° elevation° distance the controls reach',
    doc: "the least azimuth, elevation and distance the controls reach, each a number or `auto` (azimuth: unlimited, elevation: −89, distance: 0.5). In model-viewer's form (units, as `camera-orbit`) theta, phi and radius: a least phi is a greatest elevation, and `%` is of the framed distance",
  },
  'max-camera-orbit': {
    type: 'string',
    summary: 'the greatest azimuth° elevation° distance the controls reach',
    doc: `the greatest azimuth, elevation and distance the controls reach, each a number or \`auto\` (azimuth: unlimited, elevation: 89, distance: ${MAX_CAMERA_DISTANCE}). In model-viewer's form (units) theta, phi and radius: a greatest phi is a least elevation`,
  },
  'interpolation-decay': {
    type: 'number',
    summary: 'how slowly the camera eases to where the controls moved it (ms)',
    doc: 'how the camera eases towards where the controls (or `auto-rotate`) moved it: the time in milliseconds, 0..10000, in which about 63% of the way is covered; 0 jumps. With `prefers-reduced-motion: reduce` it always jumps',
  },
  'auto-rotate': {
    type: 'boolean',
    summary: 'turn the camera slowly about the target',
    doc: 'a boolean attribute: the camera turns about the target at `rotation-per-second` once nobody has moved it for `auto-rotate-delay`; not with `prefers-reduced-motion: reduce`',
  },
  'auto-rotate-delay': {
    type: 'number',
    summary: 'ms after the last interaction (and the start) before auto-rotate turns',
    doc: "how long, in milliseconds (0..1e6), `auto-rotate` waits after the element starts drawing and after each move of the user's before it turns (model-viewer's 3000)",
  },
  'rotation-per-second': {
    type: 'number',
    summary: "auto-rotate's speed: 32deg, 0.5rad or degrees a second",
    doc: "`auto-rotate`'s speed, an angle a second (`32deg`, `0.5rad`, or degrees; −3600..3600, negative turns the other way; model-viewer's 32deg). The property reads degrees",
  },
  'orbit-sensitivity': {
    type: 'number',
    summary: 'how far a drag or an arrow key turns the camera (1: the usual)',
    doc: 'multiplies how far a drag and an arrow key turn the camera, 0..100 (0: the controls do not orbit)',
  },
  'interaction-prompt': {
    type: "'auto' | 'when-focused' | 'none'",
    summary: 'a hint to drag, shown until the user first moves the camera',
    doc: "with `camera-controls`, a prompt over the scene (a swaying hand, or your own element in `slot=\"interaction-prompt\"`) once `interaction-prompt-threshold` has passed without the user moving the camera: `auto` from the start, `when-focused` from the element's focus, `none` never. The user's first move hides it for good",
  },
  'interaction-prompt-threshold': {
    type: 'number',
    summary: 'ms before the interaction prompt appears',
    doc: 'how long, in milliseconds (0..1e6), the interaction prompt waits (model-viewer\'s 3000)',
  },
  'loading': {
    type: "'auto' | 'lazy' | 'eager'",
    summary: 'lazy: nothing is made or fetched until the element nears the viewport',
    doc: '`auto` and `eager` start at once; `lazy` makes no WebGL context and fetches no `src` or `environment-image` until the element comes within 200 px of the viewport',
  },
  'poster': {
    type: 'string | null',
    summary: 'an image shown until the first frame',
    doc: 'the URL of an image shown in the element\'s box until its first frame is drawn (the `poster` slot takes any content instead)',
  },
  'reveal': {
    type: "'auto' | 'manual'",
    summary: 'manual: the poster stays until dismissPoster()',
    doc: '`auto`: the poster gives way to the first frame (with `src`, the first that shows the model); `manual`: it stays until `element.dismissPoster()`',
  },
  'alt': {
    type: 'string',
    summary: 'text alternative for assistive technology',
    doc: 'the text alternative of the image (its accessible name; the controls\' instructions are its description)',
  },
});

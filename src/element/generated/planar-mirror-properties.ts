// Written by `npm run docs:attributes` from the attribute table: do not edit.

/** The properties of `<planar-mirror>`'s attributes. Each takes its typed value (or, for numbers and lists, the attribute's text, read as the attribute reads it); null or undefined restores the default, as removing the attribute does; a bad value warns, fires `error` and is ignored (nothing is thrown into the page). Setting a property does not write its attribute. */
export interface PlanarMirrorProperties {
  /** a b c d: a·x + b·y + c·z + d = 0, normal to the reflecting side; none: no floor mirror (`plane`) */
  get plane(): [number, number, number, number] | null;
  set plane(value: readonly number[] | string | [number, number, number, number] | null | undefined);
  /** width height of the mirror quad (`size`) */
  get size(): [number, number];
  set size(value: readonly number[] | string | [number, number] | null | undefined);
  /** surface opacity: 0 perfect mirror, 1 opaque (`alpha`) */
  get alpha(): number;
  set alpha(value: number | null | undefined);
  /** keeping what is behind the mirror out of it (`clipping`) */
  get clipping(): 'oblique' | 'discard' | 'none';
  set clipping(value: 'oblique' | 'discard' | 'none' | null | undefined);
  /** the quad’s up edge (empty: +Y, or −Z for floors) (`up`) */
  get up(): [number, number, number] | null;
  set up(value: readonly number[] | string | [number, number, number] | null | undefined);
  /** x y z the quad is centred on, projected onto the plane (empty: nearest the origin) (`center`) */
  get center(): [number, number, number] | null;
  set center(value: readonly number[] | string | [number, number, number] | null | undefined);
  /** more opaque towards grazing angles (`fresnel`) */
  get fresnel(): boolean;
  set fresnel(value: boolean | null | undefined);
  /** a polished, not perfect, mirror: 0 sharp .. 1 very blurred (`roughness`) */
  get roughness(): number;
  set roughness(value: number | null | undefined);
  /** the outline: the size rectangle, its inscribed ellipse, or the points polygon (`shape`) */
  get shape(): 'rectangle' | 'ellipse' | 'polygon';
  set shape(value: 'rectangle' | 'ellipse' | 'polygon' | null | undefined);
  /** polygon corners x y, x y, … in the mirror’s frame (`points`) */
  get points(): [number, number][] | null;
  set points(value: readonly (readonly [number, number])[] | readonly number[] | string | [number, number][] | null | undefined);
  /** stencil keeps reflections inside their mirror (`masking`) */
  get masking(): 'stencil' | 'none';
  set masking(value: 'stencil' | 'none' | null | undefined);
  /** mirrors seen in mirrors, levels deep (`recursion`) */
  get recursion(): number;
  set recursion(value: number | null | undefined);
  /** no shadow mapping (`disable-shadows`) */
  get disableShadows(): boolean;
  set disableShadows(value: boolean | null | undefined);
  /** shadow map texels per side (`shadow-map-size`) */
  get shadowMapSize(): number;
  set shadowMapSize(value: number | null | undefined);
  /** auto, off, or samples per pixel (`antialias`) */
  get antialias(): string;
  set antialias(value: string | number | null | undefined);
  /** the built-in teapot, or an empty stage (`preset`) */
  get preset(): 'teapot' | 'none';
  set preset(value: 'teapot' | 'none' | null | undefined);
  /** a glTF model instead of the preset (`src`) */
  get src(): string | null;
  set src(value: string | null | undefined);
  /** auto: an opaque floor where there is no floor mirror; none: nothing under the model (`floor`) */
  get floor(): 'auto' | 'none';
  set floor(value: 'auto' | 'none' | null | undefined);
  /** the `src` model's material variant to show (empty: its own materials) (`variant-name`) */
  get variantName(): string | null;
  set variantName(value: string | null | undefined);
  /** transparent (the page shows through), environment, or a CSS colour (`background`) */
  get background(): string;
  set background(value: string | null | undefined);
  /** scales the light before tone mapping (`exposure`) */
  get exposure(): number;
  set exposure(value: number | null | undefined);
  /** the environment’s light and reflections (`environment-intensity`) */
  get environmentIntensity(): number;
  set environmentIntensity(value: number | null | undefined);
  /** an equirectangular .hdr, PNG or JPEG as the light (empty, neutral or legacy: the built-in studio) (`environment-image`) */
  get environmentImage(): string | null;
  set environmentImage(value: string | null | undefined);
  /** an equirectangular image as the background (and the light, without environment-image) (`skybox-image`) */
  get skyboxImage(): string | null;
  set skyboxImage(value: string | null | undefined);
  /** projects the sky onto the ground: the height its image was taken from (`skybox-height`) */
  get skyboxHeight(): number;
  set skyboxHeight(value: number | string | null | undefined);
  /** turns the environment about +Y, degrees (`environment-rotation`) */
  get environmentRotation(): number;
  set environmentRotation(value: number | null | undefined);
  /** the sun, which casts the shadows (`sun-intensity`) */
  get sunIntensity(): number;
  set sunIntensity(value: number | null | undefined);
  /** any CSS colour (`sun-color`) */
  get sunColor(): string;
  set sunColor(value: string | null | undefined);
  /** x y z towards the sun (`sun-direction`) */
  get sunDirection(): [number, number, number];
  set sunDirection(value: readonly number[] | string | [number, number, number] | null | undefined);
  /** whether the `src` model's own lights shade the scene (`model-lights`) */
  get modelLights(): 'on' | 'off';
  set modelLights(value: 'on' | 'off' | null | undefined);
  /** 0 no shadows .. 1 full (`shadow-intensity`) */
  get shadowIntensity(): number;
  set shadowIntensity(value: number | null | undefined);
  /** 0 hard .. 1 soft shadow edges (the shadow lookup's filter) (`shadow-softness`) */
  get shadowSoftness(): number;
  set shadowSoftness(value: number | null | undefined);
  /** the curve from scene light to the screen (`tone-mapping`) */
  get toneMapping(): 'neutral' | 'aces' | 'agx' | 'linear';
  set toneMapping(value: 'neutral' | 'aces' | 'agx' | 'linear' | null | undefined);
  /** stop the clock (`paused`) */
  get paused(): boolean;
  set paused(value: boolean | null | undefined);
  /** the clock in seconds (runs on unless paused) (`time`) */
  get time(): number;
  set time(value: number | null | undefined);
  /** the `src` model's animation to play (empty: its first) (`animation-name`) */
  get animationName(): string | null;
  set animationName(value: string | null | undefined);
  /** play the model's animation when it loads (`autoplay`) */
  get autoplay(): boolean;
  set autoplay(value: boolean | null | undefined);
  /** milliseconds one animation fades into the next (`animation-crossfade-duration`) */
  get animationCrossfadeDuration(): number;
  set animationCrossfadeDuration(value: number | null | undefined);
  /** azimuth° elevation° distance, or model-viewer's 0deg 75deg 105% (`camera-orbit`) */
  get cameraOrbit(): [number, number, number];
  set cameraOrbit(value: readonly number[] | string | [number, number, number] | null | undefined);
  /** x y z the camera looks at (m, cm, mm or auto each) (`camera-target`) */
  get cameraTarget(): [number, number, number];
  set cameraTarget(value: readonly number[] | string | [number, number, number] | null | undefined);
  /** the vertical field of view: 30deg, 0.5rad, degrees, or auto (45°) (`field-of-view`) */
  get fieldOfView(): number;
  set fieldOfView(value: number | string | null | undefined);
  /** the narrowest field of view the zoom reaches (auto: 25°) (`min-field-of-view`) */
  get minFieldOfView(): number | null;
  set minFieldOfView(value: number | string | null | undefined);
  /** the widest field of view the zoom reaches (auto: the field of view) (`max-field-of-view`) */
  get maxFieldOfView(): number | null;
  set maxFieldOfView(value: number | string | null | undefined);
  /** drag, wheel, pinch, arrow keys, +/- (`camera-controls`) */
  get cameraControls(): boolean;
  set cameraControls(value: boolean | null | undefined);
  /** the wheel and pinch scroll the page instead of zooming (`disable-zoom`) */
  get disableZoom(): boolean;
  set disableZoom(value: boolean | null | undefined);
  /** the least azimuth° elevation° distance the controls reach (`min-camera-orbit`) */
  get minCameraOrbit(): string;
  set minCameraOrbit(value: string | null | undefined);
  /** the greatest azimuth° elevation° distance the controls reach (`max-camera-orbit`) */
  get maxCameraOrbit(): string;
  set maxCameraOrbit(value: string | null | undefined);
  /** how slowly the camera eases to where the controls moved it (ms) (`interpolation-decay`) */
  get interpolationDecay(): number;
  set interpolationDecay(value: number | null | undefined);
  /** turn the camera slowly about the target (`auto-rotate`) */
  get autoRotate(): boolean;
  set autoRotate(value: boolean | null | undefined);
  /** ms after the last interaction (and the start) before auto-rotate turns (`auto-rotate-delay`) */
  get autoRotateDelay(): number;
  set autoRotateDelay(value: number | null | undefined);
  /** auto-rotate's speed: 32deg, 0.5rad or degrees a second (`rotation-per-second`) */
  get rotationPerSecond(): number;
  set rotationPerSecond(value: number | string | null | undefined);
  /** how far a drag or an arrow key turns the camera (1: the usual) (`orbit-sensitivity`) */
  get orbitSensitivity(): number;
  set orbitSensitivity(value: number | null | undefined);
  /** a hint to drag, shown until the user first moves the camera (`interaction-prompt`) */
  get interactionPrompt(): 'auto' | 'when-focused' | 'none';
  set interactionPrompt(value: 'auto' | 'when-focused' | 'none' | null | undefined);
  /** ms before the interaction prompt appears (`interaction-prompt-threshold`) */
  get interactionPromptThreshold(): number;
  set interactionPromptThreshold(value: number | null | undefined);
  /** lazy: nothing is made or fetched until the element nears the viewport (`loading`) */
  get loading(): 'auto' | 'lazy' | 'eager';
  set loading(value: 'auto' | 'lazy' | 'eager' | null | undefined);
  /** an image shown until the first frame (`poster`) */
  get poster(): string | null;
  set poster(value: string | null | undefined);
  /** manual: the poster stays until dismissPoster() (`reveal`) */
  get reveal(): 'auto' | 'manual';
  set reveal(value: 'auto' | 'manual' | null | undefined);
  /** text alternative for assistive technology (`alt`) */
  get alt(): string;
  set alt(value: string | null | undefined);
}

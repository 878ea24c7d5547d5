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
  /** an equirectangular .hdr, PNG or JPEG as the light (empty: the built-in studio) (`environment-image`) */
  get environmentImage(): string | null;
  set environmentImage(value: string | null | undefined);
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
  /** azimuth° elevation° distance (`camera-orbit`) */
  get cameraOrbit(): [number, number, number];
  set cameraOrbit(value: readonly number[] | string | [number, number, number] | null | undefined);
  /** x y z the camera looks at (`camera-target`) */
  get cameraTarget(): [number, number, number];
  set cameraTarget(value: readonly number[] | string | [number, number, number] | null | undefined);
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

// Written by `npm run docs:attributes` from the attribute table: do not edit.

/** The properties of `<mirror-surface>`'s attributes (those of `<planar-mirror>`'s own mirror). Each takes its typed value (or, for numbers and lists, the attribute's text, read as the attribute reads it); null or undefined restores the default, as removing the attribute does; a bad value warns, fires `error` and is ignored (nothing is thrown into the page). Setting a property does not write its attribute. */
export interface MirrorSurfaceProperties {
  /** a b c d: a·x + b·y + c·z + d = 0, normal to the reflecting side; none: no floor mirror (`plane`) */
  get plane(): [number, number, number, number];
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
}

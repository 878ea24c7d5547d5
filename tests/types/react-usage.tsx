// React 19 with the generated JSX types (dist/types/react.d.ts): the attributes and properties
// of the table, typed; a misspelt attribute or a value of the wrong type does not compile.
import type { RefObject } from 'react';
import 'planar-mirror';
import type { PlanarMirrorElement } from 'planar-mirror';

export function Scene() {
  return (
    <planar-mirror alpha={0.3} camera-controls disable-zoom camera-orbit="30 25 9" loading="lazy" reveal="manual" alt="A teapot">
      <mirror-surface plane="1 0 0 4" size="8 4" fresnel></mirror-surface>
    </planar-mirror>
  );
}

export function Misspelt() {
  // @ts-expect-error alpah is not an attribute of <planar-mirror>
  return <planar-mirror alpah="0.3"></planar-mirror>;
}

export function WrongChoice() {
  // @ts-expect-error loading is 'auto' | 'lazy' | 'eager'
  return <planar-mirror loading="later"></planar-mirror>;
}

export function WrongSurfaceAttribute() {
  // @ts-expect-error <mirror-surface> has no preset (TypeScript checks JSX names without a hyphen only)
  return <mirror-surface preset="none"></mirror-surface>;
}

export function Properties() {
  return <planar-mirror cameraOrbit={[30, 25, 9]} disableShadows paused={false} interpolationDecay={0}></planar-mirror>;
}

export function WithRef() {
  // React 19: a ref object of the element class (what useRef<PlanarMirrorElement>(null) returns), and events by their exact names.
  const ref: RefObject<PlanarMirrorElement | null> = { current: null };
  return (
    <planar-mirror ref={ref} src="model.glb" camera-orbit="0deg 75deg 105%" field-of-view="30deg" tone-mapping="aces"
      onload={() => ref.current?.play()} oncamera-change={(event) => console.log(event.detail.source)} onmodel-visibility={(event) => console.log(event.detail.visible)}>
      <button slot="hotspot-lid" data-position="0 1.2 0" data-normal="0 1 0">Lid</button>
    </planar-mirror>
  );
}

export function ReactStyleEventName() {
  // @ts-expect-error onLoad: React 19 adds a custom element's listener under the prop's exact name after "on" (onload); onLoad would never fire
  return <planar-mirror onLoad={() => undefined}></planar-mirror>;
}

export function WrongToneMapping() {
  // @ts-expect-error tone-mapping is 'neutral' | 'aces' | 'agx' | 'linear'
  return <planar-mirror tone-mapping="filmic"></planar-mirror>;
}

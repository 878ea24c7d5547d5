// React 19 with the generated JSX types (dist/types/react.d.ts): the attributes and properties
// of the table, typed; a misspelt attribute or a value of the wrong type does not compile.
import 'planar-mirror';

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

// Meshes as the renderers take them: one or more parts, each with its own
// base colour (and optionally a base-colour image), all in one model frame.

export interface MeshPart {
  /** xyz per vertex. */
  positions: Float32Array;
  /** Unit normals, xyz per vertex. */
  normals: Float32Array;
  /** uv per vertex (zeros when the source has none). */
  uvs: Float32Array;
  /** Triangle list. */
  indices: Uint32Array;
  /** Linear RGBA factor (glTF baseColorFactor). */
  baseColor: [number, number, number, number];
  /** sRGB-encoded base-colour image (glTF baseColorTexture), if any. */
  texture?: ImageBitmap | null;
}

export interface Mesh {
  name: string;
  parts: MeshPart[];
  /** Axis-aligned box of all parts (what the camera frames). */
  box: Box;
}

/** An axis-aligned box. */
export interface Box {
  min: [number, number, number];
  max: [number, number, number];
}

/** The axis-aligned box of every part (a unit cube when there is none). */
export function bounds(parts: MeshPart[]): Box {
  const lo = [Infinity, Infinity, Infinity];
  const hi = [-Infinity, -Infinity, -Infinity];
  for (const p of parts)
    for (let i = 0; i < p.positions.length; i += 3)
      for (let k = 0; k < 3; k++) {
        lo[k] = Math.min(lo[k], p.positions[i + k]);
        hi[k] = Math.max(hi[k], p.positions[i + k]);
      }
  if (!(lo[0] <= hi[0])) return { min: [-1, -1, -1], max: [1, 1, 1] };
  return { min: lo as [number, number, number], max: hi as [number, number, number] };
}

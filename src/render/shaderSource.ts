/**
 * GLSL sources from shaders/, with `#include "chunks/name.glsl"` resolved here (three.js's
 * own #include only knows THREE.ShaderChunk). The first download carries the chunks the
 * default scene's variants reach (Blinn-Phong, plain and enhanced, with the vertex and
 * shape-operator estimators); the rest come with the late modules (src/app/lateModules.ts,
 * allShaderChunks.ts), and a variant that reaches one of them waits for those (issue 14).
 */
import vertexShader from '../../shaders/shading.vert.glsl?raw';
import fragmentShader from '../../shaders/shading.frag.glsl?raw';
import { reachedChunks } from './includeReach.ts';
import { STYLE_CHUNKS_INCLUDE, styleChunkChain } from './styleChunks.ts';

const INITIAL_CHUNKS = import.meta.glob(
  [
    '../../shaders/chunks/common.glsl',
    '../../shaders/chunks/sharpening.glsl',
    '../../shaders/chunks/curvature.glsl',
    '../../shaders/chunks/reflectanceScaling.glsl',
    '../../shaders/chunks/blinnPhong.glsl',
    '../../shaders/chunks/specularLobe.glsl',
    '../../shaders/chunks/shadeSurface.glsl',
  ],
  { query: '?raw', import: 'default', eager: true },
) as Record<string, string>;

const chunks = new Map<string, string>();

/** Makes chunk files (import.meta.glob of shaders/chunks) available to the includes. */
export function addShaderChunks(files: Record<string, string>): void {
  for (const [path, source] of Object.entries(files)) chunks.set(path.replace(/^.*\/shaders\//, ''), source);
}
addShaderChunks(INITIAL_CHUNKS);
// written, not read: the styles' includes, from their declarations
chunks.set(STYLE_CHUNKS_INCLUDE, styleChunkChain());

const INCLUDE = /^[ \t]*#include\s+"([^"]+)"[ \t]*$/gm;

/**
 * Resolves every include; a chunk not loaded is an error. `standIn` may give the line that
 * replaces an include instead (null: resolve it).
 */
export function resolveIncludes(source: string, seen: readonly string[] = [], standIn?: (name: string) => string | null): string {
  return source.replace(INCLUDE, (line, name: string) => {
    const replacement = standIn?.(name) ?? null;
    if (replacement !== null) return replacement;
    const chunk = chunks.get(name);
    if (chunk === undefined) throw new Error(`shader chunk "${name}" not found in shaders/ (or not loaded yet)`);
    if (seen.includes(name)) throw new Error(`shader chunk "${name}" includes itself`);
    return resolveIncludes(chunk, [...seen, name], standIn);
  });
}

/**
 * A shading stage for these defines, or null while a chunk it reaches is not loaded. An
 * include it cannot reach becomes an #error line, loaded or not: in a group the
 * preprocessor skips, as includeReach.ts found, it is never read (were it read, the compile
 * error would name it). So a variant's source, and so its program, is the same whenever it
 * is made, before the late chunks or after (three.js links one program per source).
 */
function stageFor(source: string, defines: Record<string, string>): string | null {
  const reached = reachedChunks(source, defines, chunks);
  for (const name of reached) if (!chunks.has(name)) return null;
  return resolveIncludes(source, [], (name) =>
    reached.has(name) ? null : `#error shader chunk "${name}" is outside this variant's #if groups (src/render/includeReach.ts)`,
  );
}

/** The shading material's two stages for a variant's defines, or null while they need chunks not loaded. */
export function shadingStages(defines: Record<string, string>): { vertexShader: string; fragmentShader: string } | null {
  const vertex = stageFor(vertexShader, defines);
  const fragment = vertex === null ? null : stageFor(fragmentShader, defines);
  return vertex !== null && fragment !== null ? { vertexShader: vertex, fragmentShader: fragment } : null;
}

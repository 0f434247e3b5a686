/**
 * One ShaderMaterial per shader variant and comparison side, created on first use and kept.
 * Each side has uniforms of its own, written from that side's settings when it is drawn, so
 * drawing one side never has to put the other's values back. The uniforms no setting drives
 * (model radius, light, the depth-gradient buffer) are one object shared by both sides. The
 * two sides' materials of a variant have the same source, so three.js links one program.
 */
import * as THREE from 'three';
import { SETTINGS_SCHEMA, SIDE_PARAMETER_KEYS, type Settings } from '../settings/Settings.ts';
import type { CompareSide } from '../settings/compareSides.ts';
import { shadingStages } from './shaderSource.ts';
import type { ShaderVariant } from './shaderVariant.ts';
import { DIVERGING_COLORMAP } from './divergingColormap.ts';

export function hexToVector(hex: string, target = new THREE.Vector3()): THREE.Vector3 {
  const value = Number.parseInt(hex.slice(1), 16);
  return target.set(((value >> 16) & 255) / 255, ((value >> 8) & 255) / 255, (value & 255) / 255);
}

type UniformMap = Record<string, THREE.IUniform>;

/** The uniforms no setting drives: written by the renderer and its passes, the same for both sides. */
function sharedUniforms(): UniformMap {
  return {
    modelRadius: { value: 1 },
    /** The model radius in object-space units (the analytic estimator's closed forms are in them). */
    objectRadius: { value: 1 },
    lightDirection: { value: new THREE.Vector3(0, 0, 1) },
    depthGradientMap: { value: null },
    pixelFootprintPerDepth: { value: 1 },
    viewportCentre: { value: new THREE.Vector2() },
    pixelRatio: { value: 1 },
    divergingColormap: { value: DIVERGING_COLORMAP.map(([r, g, b]) => new THREE.Vector3(r, g, b)) },
    probeOutput: { value: 0 },
  };
}

/** How each per-side parameter reaches the shader, as its declaration says (parameterSpec.ts ShaderUniform). */
const SIDE_UNIFORMS = SIDE_PARAMETER_KEYS.flatMap((key) => {
  const spec = SETTINGS_SCHEMA[key];
  const how = spec.uniform ?? (spec.kind === 'number' ? 'float' : spec.kind === 'color' ? 'vec3' : 'none');
  return how === 'none' ? [] : [{ key, how }];
});

/** The uniforms update() writes from a side's settings. */
function settingUniforms(): UniformMap {
  const uniforms: UniformMap = {};
  for (const { key, how } of SIDE_UNIFORMS) {
    if (typeof how === 'object') uniforms[how.vector] ??= { value: new THREE.Vector3() };
    else uniforms[key] = { value: how === 'vec3' ? new THREE.Vector3() : 0 };
  }
  return uniforms;
}

export class ShadingMaterials {
  readonly shared: UniformMap = sharedUniforms();
  private readonly sides: Record<CompareSide, UniformMap> = {
    right: { ...this.shared, ...settingUniforms() },
    left: { ...this.shared, ...settingUniforms() },
  };

  /** All the uniforms a side's materials read: its own and the shared ones. */
  uniformsOf(side: CompareSide): UniformMap {
    return this.sides[side];
  }

  private readonly materials = new Map<string, THREE.ShaderMaterial>();

  /**
   * The depth-gradient pass's fragment stage (passShaderSource.ts), given by the viewer once
   * the passes have loaded: no variant needing it is drawn before (issue 14).
   */
  depthGradientFragmentShader: string | null = null;

  /** Whether material(variant) can be made now: its shader chunks (and pass) have loaded. */
  canMake(variant: ShaderVariant): boolean {
    return this.materials.has(`right ${variant.key}`) || this.stages(variant) !== null;
  }

  private stages(variant: ShaderVariant): { vertexShader: string; fragmentShader: string } | null {
    const stages = shadingStages(variant.defines);
    // the depth-gradient pass (Hessian pass 1, the peers' normal buffer) has a fragment stage of its own
    if (!stages || !Object.hasOwn(variant.defines, 'PASS_DEPTH_GRADIENT')) return stages;
    return this.depthGradientFragmentShader === null ? null : { ...stages, fragmentShader: this.depthGradientFragmentShader };
  }

  material(variant: ShaderVariant, side: CompareSide = 'right'): THREE.ShaderMaterial {
    const key = `${side} ${variant.key}`;
    let material = this.materials.get(key);
    if (!material) {
      const stages = this.stages(variant);
      if (stages === null) throw new Error(`shader variant ${variant.key} needs the late modules, which have not loaded`);
      material = new THREE.ShaderMaterial({
        name: side === 'right' ? `shading[${variant.key}]` : `shading[${variant.key}] left`,
        glslVersion: THREE.GLSL3,
        ...stages,
        defines: variant.defines,
        uniforms: this.sides[side],
        side: THREE.DoubleSide,
      });
      this.materials.set(key, material);
    }
    return material;
  }

  /** The settings each side's uniforms were last written from (settings objects are replaced, never changed). */
  private readonly written: Record<CompareSide, Settings | null> = { right: null, left: null };

  /** Writes every setting-driven uniform of a side; called per draw, so the same settings again write nothing. */
  update(settings: Settings, side: CompareSide = 'right'): void {
    if (this.written[side] === settings) return;
    this.written[side] = settings;
    const u = this.sides[side];
    for (const { key, how } of SIDE_UNIFORMS) {
      const value = settings[key];
      if (typeof how === 'object') (u[how.vector].value as THREE.Vector3).setComponent(how.component, value as number);
      else if (how === 'vec3') hexToVector(value as string, u[key].value);
      else u[key].value = how === 'sign' ? (value ? -1 : 1) : how === 'float' ? Number(value) : value;
    }
  }

  dispose(): void {
    for (const material of this.materials.values()) material.dispose();
    this.materials.clear();
  }
}

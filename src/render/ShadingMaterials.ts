/**
 * One ShaderMaterial per shader variant and comparison side, created on first use and kept.
 * Each side has uniforms of its own, written from that side's settings when it is drawn, so
 * drawing one side never has to put the other's values back. The uniforms no setting drives
 * (model radius, light, the depth-gradient buffer) are one object shared by both sides. The
 * two sides' materials of a variant have the same source, so three.js links one program.
 */
import * as THREE from 'three';
import type { Settings } from '../settings/Settings.ts';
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

/** The uniforms update() writes from a side's settings. */
function settingUniforms(): UniformMap {
  return {
    lambdaSharp: { value: 0 },
    lambdaCurv: { value: 0 },
    alpha: { value: 1 },
    curvatureRange: { value: 1 },
    hessianForeshortening: { value: 0 },
    radianceEnhancement: { value: 0 },
    radianceInvert: { value: 1 },
    radianceLitSpheres: { value: 0 },
    radianceTransition: { value: 0 },
    cavityRidge: { value: 0 },
    cavityValley: { value: 0 },
    exaggeration: { value: 0 },
    exaggeratedContribution: { value: 0 },
    exaggeratedSigma0: { value: 0 },
    ka: { value: 0 },
    kd: { value: 0 },
    ks: { value: 0 },
    shininess: { value: 1 },
    ambientColor: { value: new THREE.Vector3() },
    diffuseColor: { value: new THREE.Vector3() },
    specularColor: { value: new THREE.Vector3() },
    toonQ: { value: 1 },
    toonR: { value: 1 },
    toonAmbientWeight: { value: 0 },
    toonDiffuseWeight: { value: 0 },
    toonBands: { value: new THREE.Vector3() },
    toonColor1: { value: new THREE.Vector3() },
    toonColor2: { value: new THREE.Vector3() },
    toonColor3: { value: new THREE.Vector3() },
    toonColor4: { value: new THREE.Vector3() },
    goochSurface: { value: new THREE.Vector3() },
    goochWarm: { value: new THREE.Vector3() },
    goochCool: { value: new THREE.Vector3() },
    goochA: { value: 0 },
    goochB: { value: 0 },
    goochWarmOnLit: { value: true },
  };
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
    u.lambdaSharp.value = settings.lambdaSharp;
    u.lambdaCurv.value = settings.lambdaCurv;
    u.alpha.value = settings.alpha;
    u.curvatureRange.value = settings.curvatureRange;
    u.hessianForeshortening.value = settings.hessianForeshortening;
    u.radianceEnhancement.value = settings.radianceEnhancement;
    u.radianceInvert.value = settings.radianceInvert ? -1 : 1;
    u.radianceLitSpheres.value = settings.radianceLitSpheres ? 1 : 0;
    u.radianceTransition.value = settings.radianceTransition;
    u.cavityRidge.value = settings.cavityRidge;
    u.cavityValley.value = settings.cavityValley;
    u.exaggeration.value = settings.exaggeration;
    u.exaggeratedContribution.value = settings.exaggeratedContribution;
    u.exaggeratedSigma0.value = settings.exaggeratedSigma0;
    u.ka.value = settings.ka;
    u.kd.value = settings.kd;
    u.ks.value = settings.ks;
    u.shininess.value = settings.shininess;
    hexToVector(settings.ambientColor, u.ambientColor.value);
    hexToVector(settings.diffuseColor, u.diffuseColor.value);
    hexToVector(settings.specularColor, u.specularColor.value);
    u.toonQ.value = settings.toonQ;
    u.toonR.value = settings.toonR;
    u.toonAmbientWeight.value = settings.toonAmbientWeight;
    u.toonDiffuseWeight.value = settings.toonDiffuseWeight;
    u.toonBands.value.set(settings.toonBand1, settings.toonBand2, settings.toonBand3);
    hexToVector(settings.toonColor1, u.toonColor1.value);
    hexToVector(settings.toonColor2, u.toonColor2.value);
    hexToVector(settings.toonColor3, u.toonColor3.value);
    hexToVector(settings.toonColor4, u.toonColor4.value);
    hexToVector(settings.goochSurface, u.goochSurface.value);
    hexToVector(settings.goochWarm, u.goochWarm.value);
    hexToVector(settings.goochCool, u.goochCool.value);
    u.goochA.value = settings.goochA;
    u.goochB.value = settings.goochB;
    u.goochWarmOnLit.value = settings.goochWarmOnLit;
  }

  dispose(): void {
    for (const material of this.materials.values()) material.dispose();
    this.materials.clear();
  }
}

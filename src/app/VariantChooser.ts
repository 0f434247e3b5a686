/**
 * Which shader variant a side can be drawn with now, given what of the mesh's data has
 * arrived: the requested one, or its stand-in until its data come (plain before n_s, the
 * shape operator before the vertex curvatures, Lambert before exaggerated shading's first
 * scales, the previous count of scales while new ones come). Asking is what starts the
 * computation of the missing data (MeshResources).
 */
import type { Settings } from '../settings/Settings.ts';
import { sideSettings, type CompareSide } from '../settings/compareSides.ts';
import { plainCounterpart } from '../settings/modes.ts';
import { shaderVariant, type Measurement, type ShaderVariant, type VariantOptions } from '../render/shaderVariant.ts';
import type { MeshResources } from './MeshResources.ts';
import { sameSmoothing, smoothingOf } from '../settings/smoothing.ts';

export class VariantChooser {
  constructor(
    private readonly meshes: MeshResources,
    /** The whole settings (both sides): the vertex curvatures read each side's lambda. */
    private readonly appSettings: () => Settings,
    /** Settles when pending data have arrived and been drawn (ShadingApp.ready). */
    private readonly ready: () => Promise<void>,
  ) {}

  /**
   * The view's variants now: the right side's (or only) one and the left side's while
   * comparing. Asks for the smoothing they need: the left side gets a buffer of its own
   * only if it reads n_s at a sigma of its own, and shows the right side's until it arrives.
   */
  shown(settings: Settings): { variant: ShaderVariant; compareVariant: ShaderVariant | null } {
    const variant = this.now(settings);
    if (settings.compare === 'off') {
      this.meshes.askSmoothing(smoothingOf(settings), null);
      return { variant, compareVariant: null };
    }
    const left = sideSettings(settings, 'left');
    const leftNeedsOwn = shaderVariant(left).needsSmoothedNormal && !sameSmoothing(left, settings);
    this.meshes.askSmoothing(smoothingOf(settings), leftNeedsOwn ? smoothingOf(left) : null);
    const compareVariant = this.now(left, undefined, {
      leftSmoothedNormal: leftNeedsOwn && this.meshes.smoothedNormals('left') !== null,
      leftSide: true,
    });
    return { variant, compareVariant };
  }

  /** The variant to draw `settings` (a side's) with now. */
  now(settings: Settings, measurement?: Measurement, options?: VariantOptions): ShaderVariant {
    const wanted = shaderVariant(settings, measurement, options);
    // the first frame of a new mesh comes before its smoothed normals: plain until they arrive
    if (wanted.needsSmoothedNormal && !this.meshes.smoothedNormals('right') && !measurement) {
      return this.now({ ...settings, mode: plainCounterpart(settings.mode) }, measurement, options);
    }
    if (wanted.needsVertexCurvature && !this.meshes.vertexCurvatures(wanted, this.appSettings())) {
      return shaderVariant({ ...settings, curvatureMethod: 'shape-operator' }, measurement, options);
    }
    if (wanted.scaleNormals) {
      const shown = this.scaleNormalsFor(settings, wanted.scaleNormals.side);
      if (!shown) return this.now({ ...settings, mode: 'lambert' }, measurement, options);
      if (shown.count !== wanted.scaleNormals.count)
        return shaderVariant({ ...settings, exaggeratedScales: shown.count }, measurement, options);
    }
    return wanted;
  }

  /** As now(), but waits once for the data a measurement needs and no shown variant asked for. */
  async whenReady(settings: Settings, measurement?: Measurement, options?: VariantOptions): Promise<ShaderVariant> {
    const wanted = shaderVariant(settings, measurement, options);
    if (wanted.needsVertexCurvature && !this.meshes.vertexCurvatures(wanted, this.appSettings())) await this.ready();
    if (wanted.scaleNormals) {
      const shown = this.scaleNormalsFor(settings, wanted.scaleNormals.side);
      if (shown?.count !== wanted.scaleNormals.count || shown.sigma0 !== settings.exaggeratedSigma0) await this.ready();
    }
    return this.now(settings, measurement, options);
  }

  /** Asks for a side's exaggerated-shading normals; those it shows now (maybe of previous parameters). */
  private scaleNormalsFor(settings: Settings, side: CompareSide): { sigma0: number; count: number } | null {
    if (!this.meshes.info) return null;
    const count = shaderVariant(settings).scaleNormals?.count ?? 1;
    this.meshes.current({ kind: 'scaleNormals', side, sigma0: settings.exaggeratedSigma0, count });
    return this.meshes.scaleNormals(side);
  }
}

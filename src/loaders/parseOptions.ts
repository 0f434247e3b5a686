/**
 * What a caller of parseModel.ts gives besides the bytes. Its own file so that the lazily
 * loaded glTF reader (parseGltf.ts), which reads these too, needs no import of parseModel.ts.
 */

export interface ParseOptions {
  /** Where relative URIs of a .gltf resolve (a URL load). */
  baseUrl?: string;
  /**
   * The other files dropped or picked with this one (a .gltf's .bin, its textures). Without
   * baseUrl, a relative buffer URI must name one of them; they are read only when named.
   */
  siblings?: readonly File[];
  /**
   * Whether Draco-compressed glTF may be decoded. three's DRACOLoader finds its decoder
   * (three/addons/libs/draco) through `new URL(..., import.meta.url)`, which Vite bundles as
   * assets of this app: no other host is contacted. Off in Node, which cannot start its Workers.
   */
  draco?: boolean;
  onStage?: (stage: string) => void;
  /**
   * A URL load's external buffer, by absolute http(s) address: the app's one download path
   * (progress, the Cache API, the size limit, cancellation: ModelLoader). Rejects with what went wrong.
   */
  fetchBuffer?: (url: string, name: string) => Promise<ArrayBuffer>;
}

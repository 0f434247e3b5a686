/** Types of chromium.mjs, so playwright.config.ts can share its launch settings. */
export const chromiumPath: string | undefined;
export const swiftShaderArgs: string[];

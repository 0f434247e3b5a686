/** Types of benchHeadline.mjs, for its unit test. */
export const BENCH_BEGIN: string;
export const BENCH_END: string;
export const TARGETS_BEGIN: string;
export const TARGETS_END: string;
export function benchHeadline(results: unknown): string;
export function benchTargets(results: unknown): string;
export function withBenchHeadline(readme: string, results: unknown): string;
export function withBenchTargets(doc: string, results: unknown): string;

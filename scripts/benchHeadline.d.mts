/** Types of benchHeadline.mjs, for its unit test. */
export const BENCH_BEGIN: string;
export const BENCH_END: string;
export function benchHeadline(results: unknown): string;
export function withBenchHeadline(readme: string, results: unknown): string;

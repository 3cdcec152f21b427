/** The file web/src/core/families.gen.ts (absolute path). */
export declare const TARGET: string;
/** The text of families.gen.ts for the registry JSON of the core's `families()`. */
export declare function familiesTypes(json: string): string;

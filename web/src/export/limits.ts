/** The largest state file the figures open (1 MiB): a larger one is refused with a message. */
export const MAX_IMPORT_BYTES = 1 << 20;

/** The teaching page's sections, in the thesis's order. */
import { S1_1 } from './s1_1_lambda_mu';
import { S1_2 } from './s1_2_bases';
import { S2_1 } from './s2_1_gamma';
import { S2_2 } from './s2_2_beta';
import { S3_1 } from './s3_1_sphere_bezier';
import { S3_2 } from './s3_2_sphere_spline';
import { S3_4 } from './s3_4_cumulative';
import type { SectionSpec } from './types';

export const SECTIONS: readonly SectionSpec[] = [S1_1, S1_2, S2_1, S2_2, S3_1, S3_2, S3_4];

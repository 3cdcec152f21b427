/**
 * English texts of the share links' notices (what was wrong with a link, how an older one was
 * read), composed by `state/notice.ts` from the parsers' structured notices. `{name}`
 * placeholders hold values; keys starting with `where.` / `what.` / `count.` are phrases
 * placed inside other notices.
 */
export const LINK_EN = {
  // Reading the link as a whole
  unreadable: 'The link could not be read; showing the default scene.',
  's3.unreadable': 'The link could not be read; showing the default S³ scene.',
  'z.unknownFormat': 'The compressed link has an unknown format ({text}); showing the default scene.',
  'z.damaged': 'The compressed link is damaged (it could not be decompressed); showing the default scene.',
  'z.tooLong': 'The compressed link is too long ({length} characters; at most {max}); it was not read, showing the default scene.',
  'z.tooLarge': 'The compressed link expands to more than {max} bytes; it was not read, showing the default scene.',
  linkTooLong: 'The link is too long ({length} characters; at most {max}); it was not read, showing the default scene.',
  badLang: 'The language field lang={text} of the link could not be read (a malformed %-escape); it was ignored.',
  noVersion: 'The link has no version; it was read as version {version}.',
  unknownVersion: 'Unknown link version {text}; it was read as version {version}.',
  newerVersion: 'The link is from a newer version (v={n}) of Shape Splines; fields this version understands were kept.',
  upgraded: 'This link uses schema version {from}; it was upgraded to version {to}.',
  's3.notS3': 'The link does not say space=s3; it was read as an S³ link.',
  's3.noVersion': 'The link has no version; it was read as S³ version {version}.',
  's3.unknownVersion': 'Unknown link version {text}; it was read as S³ version {version}.',
  tooLong: 'Field "{field}" is too long ({length} characters; at most {max}); it was ignored.',
  unknownField: 'Unknown field {text} in the link was ignored.',

  // Fields of both link kinds
  notFlag: '{field} = {text} should be 0 or 1; using {fallback}.',
  notNumber: '{what} = {text} is not a number; using {fallback}.',
  notInteger: '{what} = {text} is not an integer; using {fallback}.',
  outside: '{what} = {value} is outside [{min}, {max}]; clamped to {clamped}.',
  outsideAllowed: '{what} = {value} is outside the allowed range [{min}, {max}]; clamped to {clamped}.',
  notNumberWhere: '{what} ({where}) = {text} is not a number; using {fallback}.',
  outsideAllowedWhere: '{what} ({where}) = {value} is outside the allowed range [{min}, {max}]; clamped to {clamped}.',
  cameraNotTwo: 'The camera in the link is not two points; using the default view.',
  cameraDegenerate: 'The camera position equals its target; using the default view.',

  // R³ links
  unknownFamily: 'Unknown curve family {text}; using {name}.',
  degreeNotInteger: 'Degree n = {text} is not an integer; using n = {n}.',
  degreeOutside: 'Degree n = {value} is outside [{min}, {max}] for {name}; using n = {n}.',
  cannotClose: '{name} cannot be closed; the polygon was opened.',
  pointCount: '{name} cannot use {count} control points; using the default polygon.',
  pointCountClosed: '{name} cannot use {count} control points (closed); using the default polygon.',
  pointNotThree: 'Control point P{i} = {text} is not three numbers; using its default.',
  valueCount: 'Expected {expected} values for {where}, got {given}; missing ones use their defaults.',
  segmentListCount: 'Expected {expected} segment lists in set {set}, got {given}; the others use neighbouring values.',
  jointListCount: 'Expected {expected} joint lists in set {set}, got {given}; the others use neighbouring values.',
  badActive: 'active = {text} is not a parameter set of this link; using set A.',
  badSel: 'sel = {text} is not a segment and a joint index; using 0,0.',
  badPoint: 'pt = {text} is not a control point index; no point is selected.',
  badPlotX: 'x = {text} should be t or s; using t.',

  // S³ links
  's3.unknownKind': 'Unknown curve kind {text}; using {kind}.',
  's3.pointCount': 'A {kind} curve cannot use {count} points (it takes {takes}); using the default points.',
  's3.pointNotFour': 'Point {i} = {text} is not four numbers w,x,y,z; using a default point.',
  's3.pointZero': 'Point {i} is zero and has no direction on S³; using a default point.',
  's3.listCountOne': 'Expected {expected} parameter list in set {set}, got {given}; the others use neighbouring values.',
  's3.listCount': 'Expected {expected} parameter lists in set {set}, got {given}; the others use neighbouring values.',
  's3.valueCount': 'Expected {expected} values for {where}, got {given}; missing ones are 0.',
  's3.badLabel': 'The label of set {set} ({text}) has characters a label cannot have; using {set}.',
  's3.unknownProjection': 'Unknown projection {text}; using {projection}.',
  's3.badPole': 'pole = {text} should be four numbers w, x, y, z, not all zero; using −1.',
  's3.badRot': 'rot = {text} should be six angles (wx, wy, wz, xy, xz, yz, in degrees); missing ones are 0.',
  's3.rotNotNumber': 'The rotation angle in the {plane} plane ({text}) is not a number; using 0.',
  's3.rotOutside': 'The rotation angle in the {plane} plane ({value}°) is outside [−180°, 180°]; clamped to {clamped}°.',
  's3.bodyCameraNotTwo': 'The orientation view’s camera in the link is not two points; using its default view.',
  's3.bodyCameraDegenerate': 'The orientation view’s camera position equals its target; using its default view.',

  // Phrases inside the notices above
  'where.shapeParams': 'the shape parameters',
  'where.shapeParamsOfSet': 'the shape parameters of set {set}',
  'where.segmentOfSet': 'segment {i} of set {set}',
  'where.jointOfSet': 'joint {i} of set {set}',
  'where.set': 'set {set}',
  'what.tangentScale': 'Tangent scale s',
  'count.range': '{min} to {max}',
} as const;

1;  % Octave script file (not a function file): helpers of tests/bench/compare-flash.
%
%   octave-cli -q compare_flash_tools.m flash FLASH_DIR MESH.ply SPHERE.ply
%       runs the reference FLASH code (garyptchoi/spherical-conformal-map, the user's checkout in
%       FLASH_DIR) on MESH, writes its sphere, prints "seconds=<wall of the map call>" and
%       "cpu_seconds=<process CPU time of the map call>".
%   octave-cli -q compare_flash_tools.m measure MESH.ply SPHERE.ply
%       prints "distortion=<mean |corner angle difference|, degrees>", "folds=<count>" for any
%       sphere with MESH's vertex order and triangles (ours or FLASH's: the same code for both).
%   octave-cli -q compare_flash_tools.m subdivide MESH.ply OUT.ply
%       one 1-to-4 midpoint subdivision (every edge split at its midpoint, no smoothing).
%
% Only our own code is here; FLASH's functions come from FLASH_DIR/mfile at run time.

function [v, f] = read_ply(path)
  fid = fopen(path, 'r');
  if fid < 0, error('cannot open %s', path); end
  cleanup = onCleanup(@() fclose(fid));
  if ~strcmp(strtrim(fgetl(fid)), 'ply'), error('%s is not a PLY file', path); end
  format = ''; elements = {};
  while true
    line = strtrim(fgetl(fid));
    words = strsplit(line);
    switch words{1}
      case 'format', format = words{2};
      case 'element', elements{end + 1} = struct('name', words{2}, 'count', str2double(words{3}), 'props', {{}});
      case 'property', elements{end}.props{end + 1} = words(2:end);
      case 'end_header', break;
    end
  end
  for k = 1:numel(elements)
    e = elements{k};
    if strcmp(format, 'ascii')
      error('%s: only binary PLY is read here', path);
    end
    if ~strcmp(format, 'binary_little_endian'), error('%s: unsupported PLY format %s', path, format); end
    if strcmp(e.name, 'vertex')
      sizes = cellfun(@(p) type_bytes(p{1}), e.props);
      raw = fread(fid, [sum(sizes), e.count], 'uint8=>uint8');
      offsets = [0, cumsum(sizes)];
      names = cellfun(@(p) p{2}, e.props, 'UniformOutput', false);
      v = zeros(e.count, 3);
      for axis = 1:3
        j = find(strcmp(names, {'x', 'y', 'z'}{axis}));
        bytes = raw(offsets(j) + 1:offsets(j + 1), :);
        v(:, axis) = double(typecast(bytes(:), octave_type(e.props{j}{1})));
      end
    elseif strcmp(e.name, 'face')
      p = e.props{1};
      if numel(e.props) ~= 1 || ~strcmp(p{1}, 'list'), error('%s: face element must hold one list', path); end
      countBytes = type_bytes(p{2}); indexBytes = type_bytes(p{3});
      raw = fread(fid, [countBytes + 3 * indexBytes, e.count], 'uint8=>uint8');
      if any(raw(1, :) ~= 3) || countBytes ~= 1, error('%s: only triangles are read here', path); end
      idx = raw(2:end, :);
      f = reshape(double(typecast(idx(:), octave_type(p{3}))), 3, []).' + 1;
    else
      sizes = cellfun(@(p) type_bytes(p{1}), e.props);
      fread(fid, sum(sizes) * e.count, 'uint8');
    end
  end
end

function n = type_bytes(t)
  switch t
    case {'char', 'uchar', 'int8', 'uint8'}, n = 1;
    case {'short', 'ushort', 'int16', 'uint16'}, n = 2;
    case {'int', 'uint', 'int32', 'uint32', 'float', 'float32'}, n = 4;
    case {'double', 'float64'}, n = 8;
    otherwise, error('unknown PLY type %s', t);
  end
end

function t = octave_type(t)
  switch t
    case {'char', 'int8'}, t = 'int8';
    case {'uchar', 'uint8'}, t = 'uint8';
    case {'short', 'int16'}, t = 'int16';
    case {'ushort', 'uint16'}, t = 'uint16';
    case {'int', 'int32'}, t = 'int32';
    case {'uint', 'uint32'}, t = 'uint32';
    case {'float', 'float32'}, t = 'single';
    case {'double', 'float64'}, t = 'double';
  end
end

function write_ply(path, v, f)
  fid = fopen(path, 'w');
  if fid < 0, error('cannot write %s', path); end
  fprintf(fid, ['ply\nformat binary_little_endian 1.0\nelement vertex %d\nproperty double x\n' ...
                'property double y\nproperty double z\nelement face %d\n' ...
                'property list uchar int vertex_indices\nend_header\n'], rows(v), rows(f));
  fwrite(fid, v.', 'double');
  idx = typecast(int32(f.' - 1)(:), 'uint8');
  fwrite(fid, [repmat(uint8(3), 1, rows(f)); reshape(idx, 12, [])], 'uint8');
  fclose(fid);
end

% Mean |angle on the sphere's chordal triangle - angle on the surface| over all corners, degrees
% (FLASH's angle_distortion, computed here so both maps are measured by the same code).
function d = mean_angle_distortion(v, f, s)
  d = mean(abs(corner_angles(s, f) - corner_angles(v, f))) * 180 / pi;
end

function a = corner_angles(x, f)
  a = zeros(3 * rows(f), 1);
  for k = 1:3
    p = x(f(:, k), :); q = x(f(:, mod(k, 3) + 1), :); r = x(f(:, mod(k + 1, 3) + 1), :);
    u = q - p; w = r - p;
    a((k - 1) * rows(f) + (1:rows(f))) = atan2(sqrt(sum(cross(u, w, 2) .^ 2, 2)), sum(u .* w, 2));
  end
end

% A triangle is folded when (b - a) x (c - a) . (a + b + c) < 0: its image turns clockwise seen
% from outside the sphere.
function n = fold_count(s, f)
  a = s(f(:, 1), :); b = s(f(:, 2), :); c = s(f(:, 3), :);
  n = sum(sum(cross(b - a, c - a, 2) .* (a + b + c), 2) < 0);
end

args = argv();
if numel(args) < 1, error('usage: compare_flash_tools.m flash|measure|subdivide ...'); end
switch args{1}
  case 'flash'
    addpath(fullfile(args{2}, 'mfile'));
    [v, f] = read_ply(args{3});
    % Warm-up on an icosahedron so the timed call does not include parsing FLASH's files.
    t = (1 + sqrt(5)) / 2;
    iv = [-1 t 0; 1 t 0; -1 -t 0; 1 -t 0; 0 -1 t; 0 1 t; 0 -1 -t; 0 1 -t; t 0 -1; t 0 1; -t 0 -1; -t 0 1];
    it = [1 12 6; 1 6 2; 1 2 8; 1 8 11; 1 11 12; 2 6 10; 6 12 5; 12 11 3; 11 8 7; 8 2 9; ...
          4 10 5; 4 5 3; 4 3 7; 4 7 9; 4 9 10; 5 10 6; 3 5 12; 7 3 11; 9 7 8; 10 9 2];
    spherical_conformal_map(iv, it);
    t0 = tic; c0 = cputime;
    s = spherical_conformal_map(v, f);
    cpu = cputime - c0; seconds = toc(t0);
    write_ply(args{4}, s, f);
    printf('seconds=%.6f\ncpu_seconds=%.6f\n', seconds, cpu);
  case 'measure'
    [v, f] = read_ply(args{2});
    [s, fs] = read_ply(args{3});
    if rows(s) ~= rows(v) || ~isequal(fs, f), error('%s does not have the triangles of %s', args{3}, args{2}); end
    printf('distortion=%.6f\nfolds=%d\nvertices=%d\n', mean_angle_distortion(v, f, s), fold_count(s, f), rows(v));
  case 'subdivide'
    [v, f] = read_ply(args{2});
    n = rows(v);
    % Unique undirected edges; each gets a new vertex at its midpoint.
    e = [f(:, [1 2]); f(:, [2 3]); f(:, [3 1])];
    [edges, ~, id] = unique(sort(e, 2), 'rows');
    m = n + reshape(id, [], 3);  % midpoints of edges (1,2), (2,3), (3,1) of every triangle
    v2 = [v; (v(edges(:, 1), :) + v(edges(:, 2), :)) / 2];
    f2 = [f(:, 1), m(:, 1), m(:, 3); m(:, 1), f(:, 2), m(:, 2); m(:, 3), m(:, 2), f(:, 3); m(:, 1), m(:, 2), m(:, 3)];
    write_ply(args{3}, v2, f2);
    printf('vertices=%d\ntriangles=%d\n', rows(v2), rows(f2));
  otherwise
    error('unknown command %s', args{1});
end

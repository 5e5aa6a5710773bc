% packing.mat read back by Octave (load): P equal to particles.csv, C to the
% symmetric contacts.mtx with the walls last, walls/wall_nodes, params.
% Usage: octave-cli check_mat.m FOLDER...   (each with packing.mat exported)
% Prints one FAIL line per failed check and exits 1 if any.
1;
function fails = expect(fails, ok, what)
  if ~ok
    printf('FAIL %s\n', what);
    fails = fails + 1;
  end
end

folders = argv();
fails = 0;
for k = 1:numel(folders)
  d = folders{k};
  m = load(fullfile(d, 'packing.mat'));
  csv = dlmread(fullfile(d, 'particles.csv'), ',', 1, 0);
  n = size(csv, 1);
  dim = size(csv, 2) - 2;
  fails = expect(fails, isequal(m.P, csv), [d ': P differs from particles.csv']);
  % contacts.mtx: comment lines start with %, then the size line, then pairs.
  fid = fopen(fullfile(d, 'contacts.mtx'));
  line = fgetl(fid);
  while line(1) == '%'
    line = fgetl(fid);
  end
  sz = sscanf(line, '%d');
  E = fscanf(fid, '%d', [2, Inf])';
  fclose(fid);
  N = sz(1);
  fails = expect(fails, N == n + 2 * dim, [d ': contacts.mtx size']);
  if isempty(E)
    A = sparse(N, N);
  else
    A = sparse(E(:, 1), E(:, 2), 1, N, N);
    A = A + A';
  end
  fails = expect(fails, issparse(m.C), [d ': C is not sparse']);
  fails = expect(fails, isequal(size(m.C), [N N]), [d ': C size']);
  fails = expect(fails, isequal(m.C, A), [d ': C differs from contacts.mtx']);
  names = {'floor', 'left', 'right', 'lid'};
  if dim == 3
    names = {'floor', 'left', 'right', 'front', 'back', 'lid'};
  end
  fails = expect(fails, iscell(m.walls) && isequal(m.walls(:)', names), [d ': walls']);
  fails = expect(fails, isequal(m.wall_nodes(:)', n + (1:2 * dim)), [d ': wall_nodes']);
  p = m.params;
  fails = expect(fails, p.n == n && p.dimension == dim, [d ': params.n, params.dimension']);
  fails = expect(fails, islogical(p.periodic), [d ': params.periodic is not logical']);
  fails = expect(fails, isa(p.seed, 'uint64'), [d ': params.seed is not uint64']);
  fails = expect(fails, ischar(p.distribution), [d ': params.distribution is not text']);
  fails = expect(fails, p.width > 0 && p.height > 0 && p.eps > 0, [d ': params.width, height, eps']);
  % The same values as the Python side reads from summary.json: printed for
  % the driver to compare (exactly, as %.17g).
  printf('PARAMS %s %.17g %.17g %d %.17g %.17g %s %d\n', d, p.width, p.height, p.periodic, p.eps, p.neck, ...
         num2str(p.seed), numel(fieldnames(p)));
end
if fails > 0
  exit(1);
end
printf('octave: %d folders ok\n', numel(folders));

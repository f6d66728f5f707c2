/*  Shared by the recorder, the diff script and the plunit tests: reading
    test/indigolog/vectors.pl and the expected files.
*/
:- module(vectors_io,
          [ vector_dir/1,               % -Dir
            vector_run/6,               % ?Id, ?Mode, -File, -Proc, -Sensing, -Exog
            expected_file/3,            % +Id, +Mode, -Path
            read_expected/3,            % +Path, -Lines, -Status
            output_lines/2,             % +String, -Lines
            documented_run/5,           % ?Id, ?Mode, -Actions, -Status, -Why
            vector_option/2,            % ?Id, ?Option
            indigolog_domain/3          % +Id, +File, -IndiGologFile
          ]).

:- use_module(library(readutil)).
:- use_module(library(lists)).
:- use_module(library(apply)).

:- prolog_load_context(directory, D),
   file_directory_name(D, Dir),
   asserta(vector_dir_(Dir)).

:- dynamic vector_dir_/1.

%!  vector_dir(-Dir) is det.
%   Dir is test/indigolog, absolute.
vector_dir(Dir) :- vector_dir_(Dir).

:- prolog_load_context(directory, D),
   file_directory_name(D, Dir),
   directory_file_path(Dir, 'vectors.pl', F),
   load_files(vectors_data:F, []).

%!  vector_run(?Id, ?Mode, -File, -Proc, -Sensing, -Exog) is nondet.
%   One run of the vectors: Mode is main or vanilla; File, Sensing and
%   Exog are absolute paths (Sensing, Exog `none` when not given).
vector_run(Id, Mode, File, Proc, Sensing, Exog) :-
    vector_dir(Dir),
    vectors_data:vector(Id, File0, Proc, Modes, Opts),
    member(Mode, Modes),
    directory_file_path(Dir, File0, File),
    opt_file(Dir, sensing, Opts, Sensing),
    opt_file(Dir, exog, Opts, Exog).

opt_file(Dir, Key, Opts, Path) :-
    Opt =.. [Key, F],
    (   memberchk(Opt, Opts)
    ->  directory_file_path(Dir, F, Path)
    ;   Path = none
    ).

%!  documented_run(?Id, ?Mode, -Actions, -Status, -Why) is nondet.
documented_run(Id, Mode, Actions, Status, Why) :-
    vectors_data:documented(Id, Mode, Actions, Status, Why).

%!  expected_file(+Id, +Mode, -Path) is det.
expected_file(Id, Mode, Path) :-
    vector_dir(Dir),
    format(atom(Base), '~w.~w.expected', [Id, Mode]),
    directory_file_path(Dir, Base, Path).

%!  read_expected(+Path, -Lines:list(string), -Status:atom) is det.
%   Lines are the action lines, Status what the `% status:` line says.
read_expected(Path, Lines, Status) :-
    read_file_to_string(Path, S, []),
    output_lines(S, All),
    include([L]>>(\+ sub_string(L, 0, _, _, "%")), All, Lines),
    (   member(L, All),
        sub_string(L, 0, _, _, "% status: ")
    ->  sub_string(L, 10, _, 0, S1),
        split_string(S1, "", " ", [S2]),
        atom_string(Status, S2)
    ;   Status = missing
    ).

%!  output_lines(+String, -Lines:list(string)) is det.
%   The lines of String, without a last empty one.
output_lines(S, Lines) :-
    split_string(S, "\n", "", L0),
    (   append(L1, [""], L0)
    ->  Lines = L1
    ;   Lines = L0
    ).

%!  vector_option(?Id, ?Option) is nondet.
vector_option(Id, Opt) :-
    vectors_data:vector(Id, _, _, _, Opts),
    member(Opt, Opts).

%!  indigolog_domain(+Id, +File, -IndiGologFile) is det.
%   The file IndiGolog runs for vector Id: File itself, or with option
%   paper_names a temporary copy with causal_val renamed causes_val.
indigolog_domain(Id, File, File) :-
    \+ vector_option(Id, paper_names),
    !.
indigolog_domain(_, File, Copy) :-
    read_file_to_string(File, S0, []),
    atomic_list_concat(Parts, 'causal_val(', S0),
    atomic_list_concat(Parts, 'causes_val(', S),
    tmp_file(paper_names, Copy0),
    atom_concat(Copy0, '.pl', Copy),
    setup_call_cleanup(open(Copy, write, Out), write(Out, S), close(Out)).

:- module(scale_support,
          [ scale_named/2               % +Name, -Scale
          ]).

/** <module> Scales by name for the tests

`paper` is the paper's scale; any other name is the file
`scales/NAME.json` of the pack (e.g. `width3`, `fine`).
*/

:- use_module(library(qgolog/qbelief/scale)).

%!  scale_named(+Name:atom, -Scale) is det.

scale_named(paper, S) :-
    paper_scale(S).
scale_named(Name, S) :-
    Name \== paper,
    atom_concat('scales/', Name, Rel0),
    atom_concat(Rel0, '.json', Rel),
    absolute_file_name(qgolog(Rel), File, [access(read)]),
    scale_from_file(File, S).

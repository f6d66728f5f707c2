:- module(qgolog_pack_info,
          [ pack_version/1,             % -Version
            pack_prolog_requirement/1,  % -Need
            prolog_version_satisfies/2, % +Have, +Need
            prolog_version_check/0
          ]).

/** <module> What pack.pl says: version and the SWI-Prolog it needs

The pack's `pack.pl` is the one place that names QGolog's version and the
SWI-Prolog version it needs (`requires(prolog >= '9.0')`).  This module
reads it as data (read_term/3, never loaded or called) for
`qgolog --version`, qgolog_version/1 of library(qgolog), and the check
that the running SWI-Prolog is recent enough.  SWI-Prolog 9.0's
pack_install/2 does not check `requires(prolog >= ...)` itself when it
installs from a directory or an archive, so QGolog checks when it is
loaded and when the command line starts.

It belongs to no layer and loads nothing of QGolog.
*/

:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).

:- multifile prolog:message//1.

%!  pack_version(-Version:atom) is det.
%
%   Version is `version/1` of pack.pl.
%
%   @error qgolog(pack_term(File, version)) if pack.pl has none.

pack_version(Version) :-
    pack_file(File),
    (   pack_term(File, version(V)),
        atom(V)
    ->  Version = V
    ;   throw(error(qgolog(pack_term(File, version)), _))
    ).

%!  pack_prolog_requirement(-Need:atom) is det.
%
%   Need is the version in `requires(prolog >= Need)` of pack.pl, such as
%   '9.0'.
%
%   @error qgolog(pack_term(File, requires)) if pack.pl has none.

pack_prolog_requirement(Need) :-
    pack_file(File),
    (   pack_term(File, requires(prolog >= N)),
        atom(N)
    ->  Need = N
    ;   throw(error(qgolog(pack_term(File, requires)), _))
    ).

%!  prolog_version_satisfies(+Have:list(integer), +Need:atom) is semidet.
%
%   The SWI-Prolog version Have (`[Major, Minor, Patch]`) is Need
%   ('9.0', '9.0.4') or later.
%
%   @error type_error(version, Need) if Need is not dotted integers.

prolog_version_satisfies(Have, Need) :-
    must_be(list(integer), Have),
    version_numbers(Need, NeedNumbers),
    at_least(Have, NeedNumbers).

at_least(_, []) :-
    !.
at_least([], [N|Ns]) :-
    !,
    at_least([0], [N|Ns]).
at_least([H|Hs], [N|Ns]) :-
    (   H > N
    ->  true
    ;   H =:= N,
        at_least(Hs, Ns)
    ).

version_numbers(Atom, Numbers) :-
    (   atom(Atom),
        atomic_list_concat(Parts, '.', Atom),
        maplist([P, N]>>( atom_number(P, N), integer(N), N >= 0 ), Parts, Numbers0)
    ->  Numbers = Numbers0
    ;   type_error(version, Atom)
    ).

%!  prolog_version_check is det.
%
%   True if the running SWI-Prolog is the version pack.pl requires or
%   later.
%
%   @error qgolog(prolog_version(Need, Have)) otherwise.

prolog_version_check :-
    pack_prolog_requirement(Need),
    current_prolog_flag(version_data, swi(Major, Minor, Patch, _)),
    Have = [Major, Minor, Patch],
    (   prolog_version_satisfies(Have, Need)
    ->  true
    ;   atomic_list_concat(Have, '.', HaveAtom),
        throw(error(qgolog(prolog_version(Need, HaveAtom)), _))
    ).

%   The pack's top directory holds pack.pl; this file is
%   prolog/qgolog/pack/info.pl.
pack_file(File) :-
    module_property(qgolog_pack_info, file(This)),
    file_directory_name(This, PackDir),
    file_directory_name(PackDir, QGologDir),
    file_directory_name(QGologDir, PrologDir),
    file_directory_name(PrologDir, Top),
    directory_file_path(Top, 'pack.pl', File).

%   pack_term(+File, ?Term): Term is the first term of File that unifies,
%   read as data.
pack_term(File, Term) :-
    catch(setup_call_cleanup(
              open(File, read, In),
              read_pack_term(In, Term),
              close(In)),
          error(_, _),
          fail).

read_pack_term(In, Term) :-
    read_term(In, T, []),
    (   T == end_of_file
    ->  fail
    ;   subsumes_term(Term, T)
    ->  Term = T
    ;   read_pack_term(In, Term)
    ).

prolog:message(error(qgolog(pack_term(File, What)), _)) -->
    [ 'There is no ~w term in ~w.'-[What, File] ].
prolog:message(error(qgolog(prolog_version(Need, Have)), _)) -->
    [ 'QGolog needs SWI-Prolog ~w or later; this is SWI-Prolog ~w.'-[Need, Have] ].

:- module(qgolog_cli_help,
          [ command_help/3              % +Stream, +Command, +Module
          ]).

/** <module> The help text of a qgolog command

Each command module declares its flags for library(main)'s argv_options/3
as opt_type/3 and opt_help/2.  argv_options/3 prints its own usage text,
but names the program "swipl ... qgolog_script.pl", spells flags with
underscores (--max_nodes) and ends the process.  command_help/3 prints
the same facts the way a user types them:

    usage: qgolog solve [--initial C1,C2,..] ...

    options:
      --max-nodes=N          Search planner: nodes for the goal search ...
*/

:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(pairs)).

%!  command_help(+Stream, +Command:atom, +Module:atom) is det.
%
%   Print the usage line and the flags of Command, whose flags Module
%   declares with opt_type/3 and opt_help/2.

command_help(Stream, Command, Module) :-
    (   catch(Module:opt_help(help(usage), Usage), _, fail)
    ->  format(Stream, "usage: qgolog~w~n", [Usage])
    ;   format(Stream, "usage: qgolog ~w [options]~n", [Command])
    ),
    findall(Key-Name-Type,
            catch(Module:opt_type(Name, Key, Type), _, fail),
            Flags0),
    keysort_flags(Flags0, Flags),
    maplist(flag_line(Module), Flags, Lines),
    Lines1 = ["--help, -h"-"Show this help and exit"|Lines],
    aggregate_width(Lines1, Width),
    format(Stream, "~noptions:~n", []),
    forall(member(Left-Help, Lines1),
           format(Stream, "  ~w~t~*|  ~w~n", [Left, Width, Help])).

%   One line per key, in the order declared; long names before short.
keysort_flags(Flags0, Flags) :-
    findall(Key, member(Key-_-_, Flags0), Keys0),
    list_to_set(Keys0, Keys),
    findall(Key-Names-Type,
            ( member(Key, Keys),
              findall(N, member(Key-N-_, Flags0), Names),
              once(member(Key-_-Type, Flags0))
            ),
            Flags).

flag_line(Module, Key-Names-Type, Left-Help) :-
    maplist(spelled, Names, Spelled),
    atomic_list_concat(Spelled, ', ', Spellings),
    type_value(Type, Value),
    atom_concat(Spellings, Value, Left),
    (   catch(Module:opt_help(Key, Help0), _, fail)
    ->  Help = Help0
    ;   Help = ""
    ).

spelled(Name, Flag) :-
    atom_length(Name, 1),
    !,
    atom_concat('-', Name, Flag).
spelled(Name, Flag) :-
    atomic_list_concat(Parts, '_', Name),
    atomic_list_concat(Parts, '-', Hyphened),
    atom_concat('--', Hyphened, Flag).

type_value(boolean, '') :- !.
type_value(oneof(Values), Value) :-
    !,
    atomic_list_concat(Values, '|', Alts),
    atom_concat('=', Alts, Value).
type_value(integer, '=N') :- !.
type_value(nonneg, '=N') :- !.
type_value(natural, '=N') :- !.
type_value(between(_, _), '=N') :- !.
type_value(file(_), '=FILE') :- !.
type_value(file, '=FILE') :- !.
type_value(_, '=VALUE').

aggregate_width(Lines, Width) :-
    pairs_keys(Lines, Lefts),
    maplist(atom_length, Lefts, Lengths),
    max_list(Lengths, Max),
    Width is min(Max, 34) + 4.

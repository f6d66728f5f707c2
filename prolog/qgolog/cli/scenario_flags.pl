:- module(qgolog_cli_scenario_flags,
          [ scenario_flags/4,           % +Options, +Keys, +Request0, -Request
            parse_count_list/3          % +Flag, +Text, -Items
          ]).

/** <module> Scenario flags of the command line

The flags `--initial`, `--goal`, `--goal-counts` and the like, shared by
`solve` and `online`: they override the entries of a scenario file, and a
goal flag replaces either kind of goal there.
*/

:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(option)).

%!  scenario_flags(+Options, +Keys:list(atom), +Request0:dict, -Request:dict) is det.
%
%   Put the value of each flag in Keys that Options holds into the
%   request dict, parsed: count lists become lists of numbers (pieces
%   that are no numbers stay atoms, for the scenario check to name),
%   quality lists lists of atoms; other values are taken as they are.

scenario_flags(Options, Keys, R0, R) :-
    foldl(flag_entry(Options), Keys, R0, R).

flag_entry(Options, Key, R0, R) :-
    Opt =.. [Key, Value],
    (   option(Opt, Options)
    ->  flag_value(Key, Value, V),
        (   goal_key(Key)
        ->  del_goals(R0, R1)
        ;   R1 = R0
        ),
        R = R1.put(Key, V)
    ;   R = R0
    ).

goal_key(goal).
goal_key(goal_counts).

del_goals(R0, R) :-
    dict_pairs(R0, T, Pairs0),
    exclude(goal_pair, Pairs0, Pairs),
    dict_pairs(R, T, Pairs).

goal_pair(Key-_) :-
    goal_key(Key).

flag_value(initial, Text, Counts) :- !, parse_count_list(initial, Text, Counts).
flag_value(goal_counts, Text, Counts) :- !, parse_count_list(goal_counts, Text, Counts).
flag_value(goal, Text, Names) :- !,
    split_string(Text, ",", " ", Parts),
    maplist(string_atom, Parts, Names).
flag_value(_, V, V).

string_atom(S, A) :-
    atom_string(A, S).

%!  parse_count_list(+Flag, +Text, -Items) is det.
%
%   Split "7,2,0" into numbers; pieces that are no numbers are kept as
%   atoms, so that the scenario check names them.

parse_count_list(_, Text, Items) :-
    split_string(Text, ",", " ", Parts),
    maplist(count_item, Parts, Items).

count_item(S, Item) :-
    (   catch(number_string(N, S), _, fail)
    ->  Item = N
    ;   atom_string(Item, S)
    ).

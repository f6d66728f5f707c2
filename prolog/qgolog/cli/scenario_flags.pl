:- module(qgolog_cli_scenario_flags,
          [ scenario_flags/4,           % +Options, +Keys, +Request0, -Request
            parse_count_list/3,         % +Flag, +Text, -Items
            one_goal_flag/1             % +Options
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
    one_goal_flag(Options),
    foldl(flag_entry(Options), Keys, R0, R).

%!  one_goal_flag(+Options) is det.
%
%   At most one of `--goal` and `--goal-counts` is given.
%
%   @error qgolog(cli(Message)) when both are.

one_goal_flag(Options) :-
    (   option(goal(_), Options),
        option(goal_counts(_), Options)
    ->  throw(error(qgolog(cli("Give the goal either as qualities (--goal) or as counts (--goal-counts), not both.")), _))
    ;   true
    ).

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

%!  parse_count_list(+Flag, +Text, -Counts:list(nonneg)) is det.
%
%   Split "7,2,0" into counts.  A count is written with decimal digits
%   only: Prolog's number syntax (0x5, 5_000, 1.0e3, "5 3" read as 53)
%   is no count a user means.
%
%   @error qgolog(cli(Message)) naming the flag and the bad piece.

parse_count_list(Flag, Text, Counts) :-
    split_string(Text, ",", " \t", Parts),
    maplist(count_item(Flag, Text), Parts, Counts).

count_item(Flag, Text, S, Count) :-
    string_codes(S, Codes),
    (   Codes = [_|_],
        forall(member(C, Codes), between(0'0, 0'9, C))
    ->  number_codes(Count, Codes)
    ;   flag_spelling(Flag, Spelled),
        (   S == ""
        ->  format(string(M), "~w: \"~w\" has an empty count; write counts as digits separated by commas, e.g. 7,2,0,11,6.",
                   [Spelled, Text])
        ;   format(string(M), "~w: \"~w\" is not a count; write counts as plain digits separated by commas, e.g. 7,2,0,11,6.",
                   [Spelled, S])
        ),
        throw(error(qgolog(cli(M)), _))
    ).

flag_spelling(Flag, Spelled) :-
    atomic_list_concat(Parts, '_', Flag),
    atomic_list_concat(Parts, '-', Hyphened),
    atom_concat('--', Hyphened, Spelled).

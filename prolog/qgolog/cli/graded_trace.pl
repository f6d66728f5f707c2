:- module(qgolog_cli_graded_trace,
          [ trace_steps/3,              % +Domain, +Events, -Steps
            trace_text/3,               % +Domain, +Steps, +Stream
            trace_json/3,               % +Domain, +Steps, -List
            fluent_value_json/2         % +Value, -Json
          ]).

/** <module> qgolog run --trace: the beliefs after every step of a run

The steps of a run are its events (qgolog_golog_interpreter) replayed
from the initial state as the interpreter applied them: an action's
effects (state_after/4) and then its sensing outcome (state_sensed/5),
an exogenous action's effects; `step(Label, State)`, the first with the
label `initially`.

For a domain with graded quantities (qgolog_qbelief_graded) each step
prints the belief table of every graded quantity in the style of the
paper's Table 1: a row per quantity, a column per quality with its
degree (blank when 0, as in the paper), then `Above` (exact models: the
share above the top of the scale), the main belief and the model's own
figures (paper: the belief position; interval: the counts still
possible, Low..High; probability: the distribution, Count:P).
Quantities of different scales or models get a table each.  For a
domain without graded quantities each step lists the fluents whose
value changed (the first step: every fluent with a value).
*/

:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(pairs)).
:- use_module(library(qgolog/golog/state)).
:- use_module(library(qgolog/golog/progress)).
:- use_module(library(qgolog/qbelief/graded_beliefs)).
:- use_module(library(qgolog/cli/render), [cell_text/2]).

%!  trace_steps(+Domain, +Events:list, -Steps:list) is det.
%
%   The states of a run: `step(initially, S0)`, then one step per event
%   (`action(A)`, `action(A, sensed(O))`, `exog(A)`, `sys(X)`).

trace_steps(Domain, Events, [step(initially, S0)|Steps]) :-
    initial_state(Domain, S0),
    foldl(event_step(Domain), Events, Steps, S0, _).

event_step(D, E, step(E, S), S0, S) :-
    event_state(E, D, S0, S).

event_state(action(A), D, S0, S) :-
    state_after(D, A, S0, S).
event_state(action(A, sensed(O)), D, S0, S) :-
    state_after(D, A, S0, S1),
    state_sensed(D, A, O, S1, S).
event_state(exog(A), D, S0, S) :-
    catch(state_after(D, A, S0, S),
          error(qgolog(undeclared_action(_)), _),
          S = S0).
event_state(sys(_), _, S, S).

                 /*******************************
                 *             TEXT             *
                 *******************************/

%!  trace_text(+Domain, +Steps, +Stream) is det.

trace_text(Domain, Steps, Out) :-
    graded_quantities(Domain, Qs),
    (   Qs == []
    ->  foldl(changes_text(Out), Steps, none, _)
    ;   forall(member(Step, Steps), beliefs_text(Out, Qs, Step))
    ).

beliefs_text(Out, Qs, step(Label, State)) :-
    label_text(Label, Text),
    format(Out, "~w~n", [Text]),
    maplist(graded_belief(State), Qs, Bs),
    groups(Bs, Groups),
    forall(member(G, Groups), group_table(Out, G)),
    nl(Out).

label_text(initially, 'Initially') :- !.
label_text(action(A), T) :- !,
    format(atom(T), '~w', [A]).
label_text(action(A, sensed(O)), T) :- !,
    format(atom(T), '~w (sensed ~w)', [A, O]).
label_text(exog(A), T) :- !,
    format(atom(T), '~w (exogenous)', [A]).
label_text(sys(X), T) :-
    format(atom(T), '~w', [X]).

%   Consecutive quantities of one scale and model share a table.
groups([], []).
groups([B|Bs], [[B|Same]|Groups]) :-
    group_key(B, K),
    take_same(Bs, K, Same, Rest),
    groups(Rest, Groups).

take_same([B|Bs], K, [B|Same], Rest) :-
    group_key(B, K),
    !,
    take_same(Bs, K, Same, Rest).
take_same(Bs, _, [], Bs).

group_key(B, Model-Names) :-
    Model = B.model,
    pairs_keys(B.degrees, Names).

group_table(Out, [B|Bs]) :-
    group_key(B, Model-Names),
    maplist(cell_text, Names, QHeads),
    figures_head(Model, FHead),
    (   Model == paper
    ->  Extra = []
    ;   Extra = ['Above']
    ),
    append([['Quantity'], QHeads, Extra, ['Belief', FHead]], Header),
    maplist(belief_line(Model), [B|Bs], Lines),
    text_table(Out, [Header|Lines]).

figures_head(paper, 'Position').
figures_head(interval, 'Counts').
figures_head(probability, 'Distribution').

belief_line(Model, B, Line) :-
    format(atom(Q), '~q', [B.quantity]),
    pairs_values(B.degrees, Ds),
    maplist(degree_cell, Ds, DCells),
    (   Model == paper
    ->  Extra = []
    ;   degree_cell(B.above, A),
        Extra = [A]
    ),
    cell_text(B.main, Main),
    figures_cell(B.figures, F),
    append([[Q], DCells, Extra, [Main, F]], Line).

degree_cell(D, '') :-
    number(D),
    D =:= 0,
    !.
degree_cell(D, T) :-
    cell_text(D, T).

figures_cell(position(P), T) :-
    cell_text(P, T).
figures_cell(counts(L, H), T) :-
    format(atom(T), '~w..~w', [L, H]).
figures_cell(distribution(D), T) :-
    (   is_list(D)
    ->  maplist(mass_text, D, Ts),
        atomic_list_concat(Ts, ' ', T)
    ;   format(atom(T), '~w', [D])
    ).

mass_text(N-P, T) :-
    rational_text(P, PT),
    format(atom(T), '~w:~w', [N, PT]).

rational_text(P, T) :-
    (   integer(P)
    ->  format(atom(T), '~w', [P])
    ;   rational(P, Num, Den)
    ->  format(atom(T), '~w/~w', [Num, Den])
    ;   format(atom(T), '~w', [P])
    ).

%   The first column left-aligned, the others right-aligned, two spaces
%   apart.
text_table(Out, Lines) :-
    Lines = [First|_],
    length(First, N),
    numlist(1, N, Is),
    maplist(column_width(Lines), Is, Ws),
    forall(member(L, Lines), table_line(Out, Ws, L)).

column_width(Lines, I, W) :-
    aggregate_all(max(Len),
                  ( member(L, Lines), nth1(I, L, C), atom_length(C, Len) ),
                  W).

table_line(Out, [W|Ws], [C|Cs]) :-
    atom_length(C, L),
    P is W - L,
    format(Out, "~w~*c", [C, P, 0' ]),
    maplist(right_cell(Out), Ws, Cs),
    nl(Out).

right_cell(Out, W, C) :-
    atom_length(C, L),
    P is W - L + 2,
    format(Out, "~*c~w", [P, 0' , C]).

%   A domain without graded quantities: what changed at each step.
changes_text(Out, step(Label, State), Prev, Pairs) :-
    state_pairs(State, Pairs),
    label_text(Label, Text),
    format(Out, "~w~n", [Text]),
    changed(Prev, Pairs, Changed),
    (   Changed == []
    ->  format(Out, "  (no fluent changed)~n", [])
    ;   forall(member(F-V, Changed), format(Out, "  ~q = ~q~n", [F, V]))
    ).

changed(none, Pairs, Pairs) :- !.
changed(Prev, Pairs, Changed) :-
    include(new_value(Prev), Pairs, Changed0),
    findall(F-unknown,
            ( member(F-_, Prev), \+ memberchk(F-_, Pairs) ),
            Lost),
    append(Changed0, Lost, Changed).

new_value(Prev, F-V) :-
    \+ ( memberchk(F-V0, Prev), V0 == V ).

                 /*******************************
                 *             JSON             *
                 *******************************/

%!  trace_json(+Domain, +Steps, -List:list(dict)) is det.
%
%   One dict per step: `step` (0 for the initial state), the event
%   (`action`, `sensed`, `exog`, `system`: strings), and `beliefs` (a
%   graded domain: quantity, model, degrees {quality: number}, above
%   (null for paper), belief, and position / low, high / distribution
%   [[count, p], ...], numbers as JSON numbers, non-integers also as an
%   exact string "n/d" under `exact`) or `changes` {fluent: value}.

trace_json(Domain, Steps, List) :-
    graded_quantities(Domain, Qs),
    foldl(step_json(Qs), Steps, List, 0-none, _).

step_json(Qs, step(Label, State), Dict, I-Prev, I1-Pairs) :-
    I1 is I + 1,
    label_json(Label, D0),
    state_pairs(State, Pairs),
    (   Qs == []
    ->  changed(Prev, Pairs, Changed),
        maplist(change_json, Changed, JPairs),
        dict_pairs(Ch, _, JPairs),
        D1 = D0.put(changes, Ch)
    ;   maplist(graded_belief(State), Qs, Bs),
        maplist(belief_json, Bs, JBs),
        D1 = D0.put(beliefs, JBs)
    ),
    Dict = D1.put(step, I).

label_json(initially, _{}) :- !.
label_json(action(A), _{action:S}) :- !,
    format(string(S), '~w', [A]).
label_json(action(A, sensed(O)), _{action:S, sensed:OS}) :- !,
    format(string(S), '~w', [A]),
    format(string(OS), '~w', [O]).
label_json(exog(A), _{exog:S}) :- !,
    format(string(S), '~w', [A]).
label_json(sys(X), _{action:S, system:true}) :-
    format(string(S), '~w', [X]).

change_json(F-V, K-J) :-
    format(atom(K), '~q', [F]),
    json_number(V, J).

belief_json(B, D) :-
    format(string(Q), '~q', [B.quantity]),
    maplist(degree_json, B.degrees, DPairs),
    dict_pairs(Degrees, _, DPairs),
    exact_pairs(B.degrees, EPairs),
    dict_pairs(Exact, _, EPairs),
    (   B.above == none
    ->  Above = null
    ;   json_number(B.above, Above)
    ),
    D0 = _{quantity:Q, model:B.model, degrees:Degrees, exact:Exact,
           above:Above, belief:B.main},
    figures_json(B.figures, D0, D).

degree_json(Q-D, Q-J) :-
    json_number(D, J).

exact_pairs(Pairs, Exact) :-
    findall(Q-T,
            ( member(Q-D, Pairs), rational(D), \+ integer(D),
              rational_text(D, T0), atom_string(T0, T) ),
            Exact).

figures_json(position(P), D0, D) :-
    json_number(P, J),
    D = D0.put(position, J).
figures_json(counts(L, H), D0, D) :-
    D = D0.put(_{low:L, high:H}).
figures_json(distribution(Dist), D0, D) :-
    (   is_list(Dist)
    ->  findall([N, J, T],
                ( member(N-P, Dist), json_number(P, J),
                  rational_text(P, T0), atom_string(T0, T) ),
                JD)
    ;   JD = Dist
    ),
    D = D0.put(distribution, JD).

json_number(V, J) :-
    fluent_value_json(V, J).

%!  fluent_value_json(+Value, -Json) is det.
%
%   Json is a fluent's value as JSON: a rational as a float, a number or
%   atom as it is, any other term as its quoted text.

fluent_value_json(V, J) :-
    (   rational(V), \+ integer(V)
    ->  J is float(V)
    ;   number(V)
    ->  J = V
    ;   atom(V)
    ->  J = V
    ;   format(string(J), "~q", [V])
    ).

:- module(test_graded_models, []).

/*  The exact graded models (graded_model(interval), graded_model(probability),
    docs/GRADED.md): the generated laws of the moving-blocks domain equal
    model_take/4 and model_put/4 of qbelief/model.pl on seeded random move
    sequences (beliefs, degrees, the share above the scale, the main
    belief, and which moves are possible); sensing (graded_senses/3)
    equal to model_observe/6 on seeded random walks of moves and
    observations, worked values, the prior of an unknown quantity and
    inconsistent observations; effects of any size on a
    scale the paper model cannot use; believed/2 with a confidence; the
    search bound against the search without it; `qgolog run --trace`
    against the degrees of the paper's Table 3 plan; bad input.  */

:- use_module(library(plunit)).
:- use_module(bin_support).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(random)).
:- use_module(library(readutil)).
:- use_module(library(process)).
:- use_module(library(http/json)).
:- use_module(library(qgolog/golog/domain)).
:- use_module(library(qgolog/golog/state)).
:- use_module(library(qgolog/golog/progress)).
:- use_module(library(qgolog/golog/eval)).
:- use_module(library(qgolog/golog/interpreter)).
:- use_module(library(qgolog/qbelief/graded)).
:- use_module(library(qgolog/qbelief/graded_beliefs)).
:- use_module(library(qgolog/qbelief/scale)).
:- use_module(library(qgolog/qbelief/model)).
:- use_module(library(qgolog/qbelief/noise)).
:- use_module(library(qgolog/qbelief/probability), [uniform_distribution/3]).
:- use_module(library(pairs)).
:- use_module(library(qgolog/cli/qgolog)).
:- use_module(tier).

qgolog_file(Rel, File) :-
    absolute_file_name(qgolog(Rel), File, [access(read)]).

:- meta_predicate with_text_domain(+, -, 0).

with_text_domain(Text, D, Goal) :-
    tmp_file_stream(text, File, S),
    write(S, Text),
    close(S),
    setup_call_cleanup(domain_load(File, D), Goal,
                       ( domain_unload(D), delete_file(File) )).

%   The paper's domain (domains/moving_blocks_graded.pl) under Model.
blocks_text(Model, Text) :-
    qgolog_file('domains/moving_blocks_graded.pl', File),
    read_file_to_string(File, T0, []),
    format(string(Text), "graded_model(~w).~n~s", [Model, T0]).

%   qgolog_main/2 in process, its output captured (for runs that end well).
cli_run(Args, Out, Status) :-
    with_output_to(string(Out), qgolog_main(Args, Status)).

                 /*******************************
                 *   LAWS AGAINST qbelief/model *
                 *******************************/

%   The generated fluents of height(C) equal the model's belief B.
same_belief(Model, Scale, S, C, B) :-
    H = height(C),
    (   Model == interval
    ->  B = iv(L, U, _),
        state_value(S, belief_low(H), GL),
        state_value(S, belief_high(H), GU),
        assertion(GL-GU == L-U)
    ;   B = pd(Dist, _),
        state_value(S, belief_distribution(H), GD),
        assertion(GD == Dist)
    ),
    model_degrees(Model, Scale, B, Pairs),
    forall(member(Q-D, Pairs),
           (   Q == above
           ->  true
           ;   state_value(S, degree(H, Q), GD1),
               assertion(GD1 =:= D)
           )),
    (   memberchk(above-DA, Pairs)
    ->  true
    ;   DA = 0
    ),
    state_value(S, degree_above(H), GA),
    assertion(GA =:= DA),
    model_main(Model, Scale, B, Main),
    state_value(S, belief(H), GM),
    assertion(GM == Main).

model_walk(_, _, _, _, _, 0) :- !.
model_walk(Model, Scale, D, S0, Bs0, N) :-
    findall(move(X,Y), action_possible(D, move(X,Y), S0), Moves),
    findall(move(X,Y),
            ( between(1, 5, X), between(1, 5, Y), X =\= Y,
              nth1(X, Bs0, BX),
              model_take_possible(Model, Scale, BX) ),
            Expected),
    assertion(Moves == Expected),
    random_member(move(X,Y), Moves),
    state_after(D, move(X,Y), S0, S),
    nth1(X, Bs0, BX0),
    model_take(Model, Scale, BX0, BX1),
    set_nth1(X, Bs0, BX1, Bs1),
    nth1(Y, Bs1, BY0),
    model_put(Model, Scale, BY0, BY1),
    set_nth1(Y, Bs1, BY1, Bs),
    forall(nth1(C, Bs, B), same_belief(Model, Scale, S, C, B)),
    N1 is N - 1,
    model_walk(Model, Scale, D, S, Bs, N1).

set_nth1(I, L0, X, L) :-
    nth1(I, L0, _, Rest),
    nth1(I, L, X, Rest).

initial_belief(Model, Scale, Q, B) :-
    model_initial(Model, Scale, Q, [], B).

models_walk(Model) :-
    paper_scale(Scale),
    blocks_text(Model, Text),
    tier_cases(8, 40, Seeds),
    with_text_domain(Text, D,
      ( initial_state(D, S0),
        maplist(initial_belief(Model, Scale),
                [medium, small, zero, large, medium], Bs0),
        forall(nth1(C, Bs0, B), same_belief(Model, Scale, S0, C, B)),
        forall(between(1, Seeds, Seed),
               ( set_random(seed(Seed)),
                 model_walk(Model, Scale, D, S0, Bs0, 30) )) )).

:- begin_tests(graded_models).

test(interval_laws_equal_model) :-
    models_walk(interval).

test(probability_laws_equal_model) :-
    models_walk(probability).

%   Sensing (graded_senses/3) against model_observe/6: seeded random
%   walks of moves and observations, the observed quality drawn from a
%   count the model holds possible (so it is consistent); after each
%   step every column's generated fluents equal the model's belief.
sensing_text(Model, E, Text) :-
    blocks_text(Model, T0),
    format(string(Text),
           "~s~nprim_action(observe(C)) :- col(C).~nposs(observe(_), true).~ngraded_senses(observe(C), height(C), noise(~q)).~n",
           [T0, E]).

possible_counts(interval, iv(L, U, _), Ns) :-
    numlist(L, U, Ns).
possible_counts(probability, pd(Dist, _), Ns) :-
    pairs_keys(Dist, Ns).

sensing_walk(_, _, _, _, _, _, 0) :- !.
sensing_walk(Model, E, Scale, D, S0, Bs0, N) :-
    random_between(1, 3, Kind),
    (   Kind =:= 1
    ->  random_between(1, 5, C),
        nth1(C, Bs0, B0),
        possible_counts(Model, B0, Ns),
        random_member(Count, Ns),
        U is random_float,
        seen_quality_sample(Scale, E, Count, U, Q),
        state_after(D, observe(C), S0, S1),
        state_sensed(D, observe(C), Q, S1, S),
        model_observe(Model, Scale, Q, E, B0, B),
        set_nth1(C, Bs0, B, Bs),
        state_value(S, seen(height(C)), Seen),
        assertion(Seen == Q)
    ;   findall(move(X,Y), action_possible(D, move(X,Y), S0), Moves),
        random_member(move(X,Y), Moves),
        state_after(D, move(X,Y), S0, S),
        nth1(X, Bs0, BX0),
        model_take(Model, Scale, BX0, BX1),
        set_nth1(X, Bs0, BX1, Bs1),
        nth1(Y, Bs1, BY0),
        model_put(Model, Scale, BY0, BY1),
        set_nth1(Y, Bs1, BY1, Bs)
    ),
    forall(nth1(I, Bs, B1), same_belief(Model, Scale, S, I, B1)),
    N1 is N - 1,
    sensing_walk(Model, E, Scale, D, S, Bs, N1).

test(sensing_equals_model_observe,
     [forall(( member(Model, [interval, probability]), member(E, [0, 1r10, 1r4]) ))]) :-
    paper_scale(Scale),
    sensing_text(Model, E, Text),
    tier_cases(6, 30, Seeds),
    with_text_domain(Text, D,
      ( initial_state(D, S0),
        maplist(initial_belief(Model, Scale),
                [medium, small, zero, large, medium], Bs0),
        forall(between(1, Seeds, Seed),
               ( set_random(seed(Seed)),
                 sensing_walk(Model, E, Scale, D, S0, Bs0, 30) )) )).

%   Worked values.  Interval: column 4 seen large (9..12) gets two
%   blocks (11..14); seen large again it keeps 11..14 (the top quality
%   covers the counts above it: above 1/2); column 2 (small, 1..4)
%   seen medium with noise 1/10 is 4..4 (only its border count can
%   look medium).  Probability, noise 1/10: column 2 seen small after
%   one put (2..5, 1/4 each): 4 looks small with probability 9/10
%   (else medium), 5 with 1/10, so 2 and 3 get 1/3, 4 3/10, 5 1/30.
test(sensing_worked_values) :-
    sensing_text(interval, 1r10, TI),
    with_text_domain(TI, D,
      ( initial_state(D, S0),
        state_after(D, move(1,4), S0, S1),
        state_after(D, move(5,4), S1, S2),
        state_sensed(D, observe(4), large, S2, S3),
        state_sensed(D, observe(2), medium, S3, S4),
        maplist(state_value(S3), [belief_low(height(4)), belief_high(height(4)),
                                  degree(height(4), large), degree_above(height(4)),
                                  belief(height(4))], V4),
        maplist(state_value(S4), [belief_low(height(2)), belief_high(height(2)),
                                  degree(height(2), small), belief(height(2))], V2) )),
    assertion(V4 == [11, 14, 1r2, 1r2, large]),
    assertion(V2 == [4, 4, 1, small]),
    sensing_text(probability, 1r10, TP),
    with_text_domain(TP, DP,
      ( initial_state(DP, P0),
        state_after(DP, move(1,2), P0, P1),
        state_sensed(DP, observe(2), small, P1, P2),
        maplist(state_value(P2), [belief_distribution(height(2)),
                                  degree(height(2), small), degree(height(2), medium),
                                  belief(height(2))], VP) )),
    assertion(VP == [[2-1r3, 3-1r3, 4-3r10, 5-1r30], 29r30, 1r30, small]).

%   A quantity with no initial belief (no graded_initially/2) is sensed
%   from the prior over the whole scale 0..12, as the blocks robot's
%   unknown column: model_observe/6 from iv(0, 12, zero) / uniform 0..12.
test(sensing_without_initial_belief, [forall(member(Model, [interval, probability]))]) :-
    paper_scale(Scale),
    format(string(Text),
           "graded_model(~w).~nt(1).~nprim_action(look(T)) :- t(T).~ngraded(h(T), scale(paper)) :- t(T).~ngraded_senses(look(T), h(T), noise(1r10)).~nposs(look(_), true).~n",
           [Model]),
    (   Model == interval
    ->  B0 = iv(0, 12, zero)
    ;   uniform_distribution(0, 12, Dist0),
        B0 = pd(Dist0, zero)
    ),
    model_observe(Model, Scale, medium, 1r10, B0, B1),
    model_observe(Model, Scale, large, 1r10, B1, B2),
    with_text_domain(Text, D,
      ( initial_state(D, S0),
        assertion(\+ state_value(S0, belief(h(1)), _)),
        state_sensed(D, look(1), medium, S0, S1),
        state_sensed(D, look(1), large, S1, S2),
        maplist(same_h_belief(Model, Scale), [S1, S2], [B1, B2]) )).

same_h_belief(Model, Scale, S, B) :-
    (   Model == interval
    ->  B = iv(L, U, _),
        state_value(S, belief_low(h(1)), GL),
        state_value(S, belief_high(h(1)), GU),
        assertion(GL-GU == L-U)
    ;   B = pd(Dist, _),
        state_value(S, belief_distribution(h(1)), GD),
        assertion(GD == Dist)
    ),
    model_degrees(Model, Scale, B, Pairs),
    forall(( member(Q-DQ, Pairs), Q \== above ),
           ( state_value(S, degree(h(1), Q), G), assertion(G =:= DQ) )),
    model_main(Model, Scale, B, Main),
    state_value(S, belief(h(1)), GM),
    assertion(GM == Main).

%   An observation the belief holds impossible is an error, as for
%   model_observe/6; an outcome that is no quality changes seen/1 only.
test(sensing_inconsistent, [forall(member(Model, [interval, probability]))]) :-
    paper_scale(Scale),
    sensing_text(Model, 0, Text),
    model_initial(Model, Scale, zero, [], B0),
    catch(model_observe(Model, Scale, large, 0, B0, _), E0, true),
    assertion(E0 = error(qgolog(inconsistent_observation(large, _)), _)),
    with_text_domain(Text, D,
      ( initial_state(D, S0),
        catch(state_sensed(D, observe(3), large, S0, _), E, true),
        state_sensed(D, observe(3), huge, S0, S1),
        state_pairs(S0, P0),
        state_pairs(S1, P1) )),
    assertion(E = error(qgolog(graded_inconsistent_observation(height(3), large, "0..0")), _)),
    message_text(E, Text1),
    assertion(Text1 == "Seeing height(3) as large is impossible under the belief (counts 0..0): the sensor or the world contradicts the belief model."),
    subtract(P1, P0, New),
    assertion(New == [seen(height(3))-huge]).

message_text(E, Text) :-
    once(phrase(prolog:message(E), [Format-Args])),
    format(string(Text), Format, Args).

%   Effects of size 2, -3 on a scale without {0} and of unequal widths
%   (refused by the paper model): equal to 2 puts / 3 takes of the model.
odd_scale_text(Model, Text) :-
    format(string(Text),
"graded_model(~w).
c(1).
prim_action(put2(C)) :- c(C).
prim_action(take3(C)) :- c(C).
prim_action(put(C)) :- c(C).
poss(put2(_), true).
poss(take3(_), true).
poss(put(_), true).
graded(q(C), scale([q(none,0,1), q(few,2,4), q(many,5,9)])) :- c(C).
graded_effect(put2(C), q(C), 2).
graded_effect(take3(C), q(C), -3).
graded_effect(put(C), q(C), 1).
graded_initially(q(1), few).
", [Model]).

odd_scale(scale{name:inline, qualities:[q(none,0,1), q(few,2,4), q(many,5,9)]}).

odd_after(M, Sc, put2(_), B0, B) :- model_put(M, Sc, B0, B1), model_put(M, Sc, B1, B).
odd_after(M, Sc, take3(_), B0, B) :-
    model_take(M, Sc, B0, B1), model_take(M, Sc, B1, B2), model_take(M, Sc, B2, B).
odd_after(M, Sc, put(_), B0, B) :- model_put(M, Sc, B0, B).

odd_walk(_, _, _, _, _, 0) :- !.
odd_walk(M, Sc, D, S0, B0, N) :-
    random_member(A, [put2(1), take3(1), put(1)]),
    state_after(D, A, S0, S),
    odd_after(M, Sc, A, B0, B),
    (   M == interval
    ->  B = iv(L, U, _),
        state_value(S, belief_low(q(1)), GL),
        state_value(S, belief_high(q(1)), GU),
        assertion(GL-GU == L-U)
    ;   B = pd(Dist, _),
        state_value(S, belief_distribution(q(1)), GD),
        assertion(GD == Dist)
    ),
    model_degrees(M, Sc, B, Pairs),
    forall(( member(Q-DQ, Pairs), Q \== above ),
           ( state_value(S, degree(q(1), Q), G), assertion(G =:= DQ) )),
    (   A == put(1)                     % unit effects: the main belief too
    ->  model_main(M, Sc, B, Main),
        state_value(S, belief(q(1)), GM),
        assertion(GM == Main)
    ;   true
    ),
    N1 is N - 1,
    odd_walk(M, Sc, D, S, B, N1).

test(any_effect_size_any_scale, [forall(member(M, [interval, probability]))]) :-
    odd_scale(Sc),
    odd_scale_text(M, Text),
    with_text_domain(Text, D,
      ( initial_state(D, S0),
        model_initial(M, Sc, few, [], B0),
        forall(between(1, 6, Seed),
               ( set_random(seed(Seed)),
                 odd_walk(M, Sc, D, S0, B0, 20) )) )).

test(paper_model_refuses_odd_scale, [throws(error(qgolog(at(_, not_paper_scale(inline, no_zero))), _))]) :-
    odd_scale_text(paper, Text),
    with_text_domain(Text, _, true).

%   Column 1 seen medium: uniform on 5..8; one take: 4..7, P(medium) = 3/4.
test(believed_with_confidence) :-
    blocks_text(probability, T0),
    string_concat("graded_confidence(3r4).\n", T0, T1),
    blocks_text(interval, TI),
    with_text_domain(T1, D,
      ( initial_state(D, S0), state_after(D, move(1,2), S0, S1),
        assertion(holds(D, believed(height(1), medium), S1)),
        assertion(\+ holds(D, believed(height(1), small), S1)),
        state_after(D, move(1,2), S1, S2),      % 3..6: P(medium) = 1/2
        assertion(\+ holds(D, believed(height(1), medium), S2)) )),
    with_text_domain(T0, D2,                    % confidence 1 by default
      ( initial_state(D2, S0b), state_after(D2, move(1,2), S0b, S1b),
        assertion(\+ holds(D2, believed(height(1), medium), S1b)),
        state_value(S1b, degree(height(1), medium), DM),
        assertion(DM == 3r4) )),
    with_text_domain(TI, D3,                    % interval: certain only
      ( initial_state(D3, S0c),
        assertion(holds(D3, believed(height(1), medium), S0c)),
        state_after(D3, move(1,2), S0c, S1c),
        assertion(\+ holds(D3, believed(height(1), medium), S1c)),
        assertion(holds(D3, believed(height(3), zero), S1c)),
        assertion(holds(D3, neg(believed(height(2), zero)), S1c)) )).

%   The bound of shortest/2 is sound: with it and without it the same
%   plan is found (the shortest, first in the order of the program).
two_columns_text(Model, Seen, Goal, Bound, Text) :-
    Seen = [S1, S2], Goal = [G1, G2],
    (   Bound == yes
    ->  Proc = "proc(main, shortest([star(pi(X, pi(Y, move(X,Y)))), ?(graded_goals)], N^graded_steps_needed(N)))."
    ;   Proc = "proc(main, shortest([star(pi(X, pi(Y, move(X,Y)))), ?(graded_goals)]))."
    ),
    format(string(Text),
"graded_model(~w).
col(N) :- N=1; N=2; N=3.
prim_action(move(X,Y)) :- col(X), col(Y).
graded(height(C), scale(paper)) :- col(C).
graded_effect(move(X,_), height(X), -1).
graded_effect(move(_,Y), height(Y), +1).
poss(move(X,Y), and(neg(X=Y), neg(believed(height(X), zero)))).
graded_initially(height(1), ~w).
graded_initially(height(2), ~w).
graded_initially(height(3), zero).
graded_goal(height(1), ~w).
graded_goal(height(2), ~w).
~s
", [Model, S1, S2, G1, G2, Proc]).

plan(Text, Actions) :-
    with_text_domain(Text, D,
      ( program_run(D, main, [max_nodes(200000)], Run),
        Run = run(_, final, _),
        run_actions(Run, Actions) )).

test(bound_is_sound, [forall(( member(M, [interval, probability, paper]),
                               member(Seen-Goal, [[small, zero]-[zero, small],
                                                  [medium, small]-[small, medium],
                                                  [small, small]-[zero, medium]]) ))]) :-
    two_columns_text(M, Seen, Goal, yes, T1),
    two_columns_text(M, Seen, Goal, no, T2),
    plan(T1, P1),
    plan(T2, P2),
    assertion(P1 == P2).

%   small 1..4 to zero needs 4 takes (the failed ones stay at 0); zero
%   to small takes 1..4 puts: exactly 4 moves under the interval model.
test(interval_plan_certain) :-
    two_columns_text(interval, [small, zero], [zero, small], yes, T),
    plan(T, P),
    assertion(P == [move(1,2), move(1,2), move(1,2), move(1,2)]).

%   A conditional effect under the exact models: fills cool the tank
%   by one only while it is not believed cold.
tank_text(Model, Text) :-
    format(string(Text),
"graded_model(~w).
tank(t).
prim_action(heat(T)) :- tank(T).
prim_action(fill(T)) :- tank(T).
poss(heat(_), true).
poss(fill(_), true).
graded(level(T), scale([q(empty,0,0), q(low,1,4), q(half,5,8), q(full,9,12)])) :- tank(T).
graded(temp(T), scale([q(cold,0,0), q(warm,1,2), q(hot,3,4)])) :- tank(T).
graded_effect(heat(T), temp(T), +1).
graded_effect(fill(T), level(T), 2).
graded_effect(fill(T), temp(T), -1, neg(believed(temp(T), cold))).
graded_initially(level(t), empty).
graded_initially(temp(t), warm).
", [Model]).

temp_counts(interval, S, L-U) :-
    state_value(S, belief_low(temp(t)), L),
    state_value(S, belief_high(temp(t)), U).
temp_counts(probability, S, D) :-
    state_value(S, belief_distribution(temp(t)), D).

test(conditional_effect_exact, [forall(member(M-Expected,
        [ interval-[1-2, 0-1, 0-0, 0-0],
          probability-[[1-1r2, 2-1r2], [0-1r2, 1-1r2], [0-1], [0-1]] ]))]) :-
    tank_text(M, Text),
    with_text_domain(Text, D,
      ( initial_state(D, S0),
        foldl(fill_step(D), [1, 2, 3], Ss, S0, _),
        maplist(temp_counts(M), [S0|Ss], Counts) )),
    assertion(Counts == Expected).

fill_step(D, _, S, S0, S) :-
    state_after(D, fill(t), S0, S).

test(override_model) :-
    qgolog_file('domains/moving_blocks_graded.pl', File),
    with_graded_model(interval, domain_load(File, D)),
    graded_quantities(D, Qs),
    domain_unload(D),
    assertion(Qs = [quantity(height(1), interval, [zero, small, medium, large])|_]),
    length(Qs, 5).

                 /*******************************
                 *            TRACE             *
                 *******************************/

%   The paper's Table 3 plan: after move(1,2) column 1 is medium 3/4,
%   small 1/4 and column 2 small 3/4, medium 1/4; the end as in the
%   paper (every column's goal quality above 0.5).
test(trace_table3_text, [nondet]) :-
    qgolog_file('domains/moving_blocks_graded.pl', File),
    cli_run([run, File, '--trace'], Out, Status),
    assertion(Status == 0),
    split_string(Out, "\n", "", Lines),
    nth1(I, Lines, "move(1,2)"), I > 10,
    !,
    I1 is I + 1, I2 is I + 2, I3 is I + 3,
    nth1(I1, Lines, Head),
    nth1(I2, Lines, Row1),
    nth1(I3, Lines, Row2),
    split_string(Head, " ", " ", H0), exclude(==(""), H0, HW),
    assertion(HW == ["Quantity", "Zero", "Small", "Medium", "Large", "Belief", "Position"]),
    split_string(Row1, " ", " ", R10), exclude(==(""), R10, R1),
    assertion(R1 == ["height(1)", "0.25", "0.75", "Medium", "7"]),
    split_string(Row2, " ", " ", R20), exclude(==(""), R20, R2),
    assertion(R2 == ["height(2)", "0.75", "0.25", "Small", "5"]),
    % the columns: 0.25 under Small, 0.75 under Medium
    sub_string(Head, BS, _, _, "Small"), sub_string(Head, BM, _, _, "Medium"),
    sub_string(Row1, B25, _, _, "0.25"), sub_string(Row1, B75, _, _, "0.75"),
    assertion((B25 > BS - 4, B25 < BM)),
    assertion(B75 > B25 + 4).

%   Every step of the JSON trace against the paper model's own degrees
%   (qbelief/model.pl) along the plan.
test(trace_table3_json) :-
    qgolog_file('domains/moving_blocks_graded.pl', File),
    cli_run([run, File, '--trace', '--format', json], Out, Status),
    assertion(Status == 0),
    atom_json_dict(Out, Dict, []),
    Trace = Dict.trace,
    length(Trace, 10),
    paper_scale(Sc),
    maplist(initial_belief(paper, Sc),
            [medium, small, zero, large, medium], Bs0),
    foldl(trace_step_matches(Sc), Trace, Bs0, _),
    Trace = [_, Step1|_],
    Step1.beliefs = [C1|_],
    assertion(C1.degrees.medium =:= 0.75),
    assertion(C1.degrees.small =:= 0.25),
    assertion(C1.exact.medium == "3/4"),
    last(Trace, Last),
    maplist(goal_degree_above_half,
            Last.beliefs, [small, small, medium, medium, small]).

goal_degree_above_half(Belief, Goal) :-
    get_dict(Goal, Belief.degrees, V),
    assertion(V > 0.5).

trace_step_matches(Sc, Step, Bs0, Bs) :-
    (   get_dict(action, Step, A)
    ->  term_string(move(X, Y), A),
        nth1(X, Bs0, BX0), model_take(paper, Sc, BX0, BX),
        set_nth1(X, Bs0, BX, Bs1),
        nth1(Y, Bs1, BY0), model_put(paper, Sc, BY0, BY),
        set_nth1(Y, Bs1, BY, Bs)
    ;   Bs = Bs0
    ),
    foldl(json_belief_matches(Sc), Step.beliefs, Bs, 0, _).

json_belief_matches(Sc, JB, B, I0, I) :-
    I is I0 + 1,
    model_degrees(paper, Sc, B, Pairs),
    forall(member(Q-D, Pairs),
           ( get_dict(Q, JB.degrees, JD), assertion(abs(JD - D) < 1.0e-9) )),
    model_main(paper, Sc, B, Main),
    atom_string(Main, MainS),
    assertion(JB.belief == MainS).

test(trace_exact_model_figures) :-
    blocks_text(probability, T0),
    % a one-action procedure, run with its trace
    string_concat(T0, "proc(one, move(1,2)).\n", T1),
    tmp_file_stream(text, F1, S1), write(S1, T1), close(S1),
    cli_run([run, F1, '--proc', one, '--trace'], Out, Status),
    delete_file(F1),
    assertion(Status == 0),
    split_string(Out, "\n", "", Lines),
    once(( member(L, Lines), sub_string(L, 0, _, _, "height(1)"),
           sub_string(L, _, _, _, "4:1/4 5:1/4 6:1/4 7:1/4") )),
    once(( member(L2, Lines), sub_string(L2, 0, _, _, "Quantity"),
           split_string(L2, " ", " ", W0), exclude(==(""), W0, Ws),
           Ws == ["Quantity", "Zero", "Small", "Medium", "Large", "Above",
                  "Belief", "Distribution"] )),
    once(( member(L3, Lines), sub_string(L3, 0, _, _, "height(4)"),
           sub_string(L3, _, _, 0, "9:1/4 10:1/4 11:1/4 12:1/4") )).

test(trace_plain_domain) :-
    qgolog_file('domains/counter.pl', File),
    cli_run([run, File, '--trace'], Out, Status),
    assertion(Status == 0),
    assertion(sub_string(Out, _, _, _, "Initially\n  count = 0\n")),
    assertion(sub_string(Out, _, _, _, "add(2)\n  count = 2\n")).

                 /*******************************
                 *          BAD INPUT           *
                 *******************************/

bad_run(Text, Args, Err, Status) :-
    tmp_file_stream(text, File, S),
    write(S, Text),
    close(S),
    append([run, File], Args, Argv),
    bin_run(Argv, _, Err0, Status),
    delete_file(File),
    file_base_name(File, Base),
    atomic_list_concat(Parts, Base, Err0),
    atomic_list_concat(Parts, 'F', Err1),
    atom_string(Err1, Err).

one_line(Err) :-
    split_string(Err, "\n", "", Ls),
    exclude(==(""), Ls, [_]).

head_text("col(1). col(2).\nprim_action(a(C)) :- col(C).\nposs(a(_), true).\n").

test(unknown_model) :-
    head_text(H),
    string_concat(H, "graded_model(fuzzy).\ngraded(h(C), scale(paper)) :- col(C).\nproc(main, a(1)).\n", T),
    bad_run(T, [], Err, Status),
    assertion(Status == 2),
    assertion(sub_string(Err, _, _, _, "F:4: Unknown belief model fuzzy (the models are: paper, interval, probability).")),
    assertion(one_line(Err)).

test(model_flag_unknown) :-
    qgolog_file('domains/moving_blocks_graded.pl', File),
    bin_run([run, File, '--model', fuzzy], _, Err, Status),
    assertion(Status == 2),
    assertion(sub_string(Err, _, _, _, "fuzzy")),
    assertion(one_line(Err)).

test(model_flag_plain_domain) :-
    qgolog_file('domains/counter.pl', File),
    bin_run([run, File, '--model', interval], _, Err, Status),
    assertion(Status == 2),
    assertion(sub_string(Err, _, _, _, "--model applies to graded domains")).

test(bad_confidence) :-
    head_text(H),
    string_concat(H, "graded_model(probability).\ngraded_confidence(3r2).\ngraded(h(C), scale(paper)) :- col(C).\nproc(main, a(1)).\n", T),
    bad_run(T, [], Err, Status),
    assertion(Status == 2),
    assertion(sub_string(Err, _, _, _, "F:5: the confidence 3r2 of graded_confidence must be a number above 0 and at most 1.")).

test(model_twice) :-
    head_text(H),
    string_concat(H, "graded_model(interval).\ngraded_model(paper).\ngraded(h(C), scale(paper)) :- col(C).\nproc(main, a(1)).\n", T),
    bad_run(T, [], Err, Status),
    assertion(Status == 2),
    assertion(sub_string(Err, _, _, _, "F:5: a domain declares graded_model once")).

test(exact_scale_any_contiguous) :-
    head_text(H),
    string_concat(H, "graded(h(C), scale([q(low,0,2), q(high,3,3)])) :- col(C).\ngraded_initially(h(C), low) :- col(C).\nproc(main, a(1)).\n", T),
    bad_run(T, [], Err, Status),             % the paper model refuses it
    assertion(Status == 2),
    assertion(sub_string(Err, _, _, _, "F:4: Scale inline does not fit the paper model: its first quality must be exactly {0}.")),
    bad_run(T, ['--model', interval], Err2, Status2),
    assertion(Status2 == 0),
    assertion(Err2 == "").

test(exact_scale_no_above) :-
    head_text(H),
    string_concat(H, "graded_model(interval).\ngraded(h(C), scale([q(low,0,2), q(above,3,3)])) :- col(C).\nproc(main, a(1)).\n", T),
    bad_run(T, [], Err, Status),
    assertion(Status == 2),
    assertion(sub_string(Err, _, _, _, "F:5: the exact models name the counts above the top of a scale `above`")).

%   A graded_initially rule: the quality its body gives is checked when
%   the domain is loaded, for every model.
initially_rule_text(T) :-
    head_text(H),
    string_concat(H, "graded(h(C), scale(paper)) :- col(C).\nseen(1, zero). seen(2, huge).\ngraded_initially(h(C), Q) :- seen(C, Q).\nproc(main, a(1)).\n", T).

test(initially_rule_unknown_quality) :-
    initially_rule_text(T),
    bad_run(T, [], Err, Status),
    assertion(Status == 2),
    assertion(sub_string(Err, _, _, _, "F:6: h(2) names the quality huge, which the scale of h(2) does not have (it has: zero, small, medium, large).")),
    assertion(one_line(Err)).

test(initially_rule_unknown_quality_exact,
     [ forall(member(M, [interval, probability])),
       throws(error(qgolog(at(src(_, 6), graded_unknown_quality(h(2), huge, [zero, small, medium, large]))), _)) ]) :-
    initially_rule_text(T),
    with_graded_model(M, with_text_domain(T, _, true)).

test(initially_rule_unknown_quantity) :-
    head_text(H),
    string_concat(H, "graded(h(C), scale(paper)) :- col(C).\ngraded_initially(w(C), zero) :- col(C).\nproc(main, a(1)).\n", T),
    bad_run(T, [], Err, Status),
    assertion(Status == 2),
    assertion(sub_string(Err, _, _, _, "F:5: w(_) is not a declared graded quantity")).

test(initially_rule_var_head) :-
    head_text(H),
    string_concat(H, "graded(h(C), scale(paper)) :- col(C).\ngraded_initially(X, zero) :- col(C), X = h(C).\nproc(main, a(1)).\n", T),
    bad_run(T, [], Err, Status),
    assertion(Status == 2),
    assertion(sub_string(Err, _, _, _, "F:5: the head of a graded_initially rule must name its quantity")).

test(initially_rule_ok, [forall(member(M, [paper, interval, probability]))]) :-
    head_text(H),
    string_concat(H, "graded(h(C), scale(paper)) :- col(C).\ngraded_initially(h(C), small) :- col(C).\nproc(main, a(1)).\n", T),
    with_graded_model(M, with_text_domain(T, D,
        ( initial_state(D, S),
          state_value(S, belief(h(2)), B),
          state_value(S, degree(h(2), small), DS) ))),
    assertion(B == small),
    assertion(DS == 1).

:- end_tests(graded_models).

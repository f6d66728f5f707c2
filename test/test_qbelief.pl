:- module(test_qbelief, []).

/*  Tests of the scales and the paper's triangular belief model, with the
    paper's Tables 1 and 2 as test vectors.  */

:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(random)).
:- use_module(library(qgolog/qbelief/scale)).
:- use_module(library(qgolog/qbelief/paper)).
:- use_module(library(qgolog/blocks/tables)).

%   The rows of the paper's Table 2, counts 12 down to 0, blank = 0.
paper_table2(12, [large-[1,0.75,0.5,0.25,0,0,0,0,0,0,0,0,0],
                  medium-[0,0.25,0.5,0.75,1,0.75,0.5,0.25,0,0,0,0,0],
                  small-[0,0,0,0,0,0.25,0.5,0.75,1,0.75,0.5,0.25,0],
                  zero-[0,0,0,0,0,0,0,0,0,0.25,0.5,0.75,1]]).
paper_table2(11, [large-[0,1,0.75,0.5,0.25,0,0,0,0,0,0,0,0],
                  medium-[0,0,0.25,0.5,0.75,1,0.75,0.5,0.25,0,0,0,0],
                  small-[0,0,0,0,0,0,0.25,0.5,0.75,1,0.75,0.5,0.25],
                  zero-[0,0,0,0,0,0,0,0,0,0,0.25,0.5,0.75]]).
paper_table2(10, [large-[0,0,1,0.75,0.5,0.25,0,0,0,0,0,0,0],
                  medium-[0,0,0,0.25,0.5,0.75,1,0.75,0.5,0.25,0,0,0],
                  small-[0,0,0,0,0,0,0,0.25,0.5,0.75,1,0.75,0.5],
                  zero-[0,0,0,0,0,0,0,0,0,0,0,0.25,0.5]]).
paper_table2(9,  [large-[0,0,0,1,0.75,0.5,0.25,0,0,0,0,0,0],
                  medium-[0,0,0,0,0.25,0.5,0.75,1,0.75,0.5,0.25,0,0],
                  small-[0,0,0,0,0,0,0,0,0.25,0.5,0.75,1,0.75],
                  zero-[0,0,0,0,0,0,0,0,0,0,0,0,0.25]]).

table_degrees(Count, Quality, Degrees) :-
    paper_scale(S),
    belief_table(S, Count, table(_, _, _, Rows)),
    format(atom(Label), '~w(n,s)', [Quality]),
    memberchk(row(Label, Cells), Rows),
    maplist([C, D]>>(C == '' -> D = 0 ; D = C), Cells, Degrees).

same_numbers(Xs, Ys) :-
    maplist([X, Y]>>(X =:= Y), Xs, Ys).

%   Random walk of takes and puts on one column, respecting the
%   precondition; Beliefs is the list of beliefs visited.
random_walk(Scale, Quality, Steps, Beliefs) :-
    observed_belief(Scale, Quality, B0),
    walk(Steps, Scale, B0, Beliefs).

walk(0, _, B, [B]) :- !.
walk(K, Scale, B0, [B0|Bs]) :-
    (   take_possible(Scale, B0), maybe
    ->  belief_after_take(Scale, B0, B1)
    ;   belief_after_put(Scale, B0, B1)
    ),
    K1 is K - 1,
    walk(K1, Scale, B1, Bs).

test_scale(S) :- paper_scale(S).
test_scale(S) :- width_scale(1, [zero, one, two], S).
test_scale(S) :- width_scale(2, [zero, small, medium, large], S).
test_scale(S) :- width_scale(3, [zero, small, medium, large], S).
test_scale(S) :- width_scale(5, [zero, low, mid, high, top, max], S).

:- begin_tests(qbelief_tables_1_2).

test(table1_rows, forall(member(Q, [large, medium, small, zero]))) :-
    paper_table2(11, Rows),
    memberchk(Q-Expected, Rows),
    table_degrees(11, Q, Degrees),
    same_numbers(Degrees, Expected).

test(table2_rows, forall(( member(N, [12, 11, 10, 9]),
                           member(Q, [large, medium, small, zero])))) :-
    paper_table2(N, Rows),
    memberchk(Q-Expected, Rows),
    table_degrees(N, Q, Degrees),
    same_numbers(Degrees, Expected).

test(table1_header, Qs == [large,large,large,large,medium,medium,medium,medium,
                           small,small,small,small,zero]) :-
    paper_scale(S),
    belief_table(S, 11, table(_, _, Counts, [row(qualities, Qs)|_])),
    assertion(Counts == [12,11,10,9,8,7,6,5,4,3,2,1,0]).

test(table_above_top, throws(error(qgolog(count_out_of_scale(13, 12)), _))) :-
    paper_scale(S),
    belief_table(S, 13, _).

:- end_tests(qbelief_tables_1_2).

:- begin_tests(qbelief_paper_model).

test(observed_large) :-
    paper_scale(S),
    observed_belief(S, large, B),
    belief_degrees(S, B, Pairs),
    assertion(Pairs == [zero-0, small-0, medium-0, large-1]).

test(one_take_from_large) :-
    paper_scale(S),
    observed_belief(S, large, B0),
    belief_after_take(S, B0, B),
    belief_degrees(S, B, Pairs),
    assertion(Pairs == [zero-0, small-0, medium-1r4, large-3r4]),
    assertion(belief_main(B, large)).

test(tie_keeps_previous_belief) :-
    paper_scale(S),
    observed_belief(S, large, B0),
    belief_after_take(S, B0, B1),
    belief_after_take(S, B1, B2),
    assertion(belief_main(B2, large)),
    belief_after_take(S, B2, B3),
    assertion(belief_main(B3, medium)),
    belief_after_put(S, B3, B4),
    assertion(belief_main(B4, medium)),
    belief_after_put(S, B4, B5),
    assertion(belief_main(B5, large)).

test(saturates_at_top) :-
    paper_scale(S),
    observed_belief(S, large, B0),
    belief_after_put(S, B0, B),
    assertion(B == B0).

test(zero_blocks_take, fail) :-
    paper_scale(S),
    observed_belief(S, zero, B),
    take_possible(S, B).

test(zero_needs_three_puts_to_give) :-
    paper_scale(S),
    observed_belief(S, zero, B0),
    belief_after_put(S, B0, B1),
    belief_after_put(S, B1, B2),
    assertion(\+ take_possible(S, B1)),
    assertion(\+ take_possible(S, B2)),
    belief_after_put(S, B2, B3),
    assertion(take_possible(S, B3)).

test(take_impossible_raises, error(domain_error(take_possible, _))) :-
    paper_scale(S),
    observed_belief(S, zero, B),
    belief_after_take(S, B, _).

test(goal_is_strict) :-
    paper_scale(S),
    observed_belief(S, medium, B0),
    belief_after_put(S, B0, B1),
    belief_after_put(S, B1, B2),
    assertion(\+ goal_holds(S, B2, large)),
    assertion(\+ goal_holds(S, B2, medium)),
    belief_after_put(S, B2, B3),
    assertion(goal_holds(S, B3, large)).

test(goal_positions_paper) :-
    paper_scale(S),
    findall(Q-L-H, (member(Q, [zero, small, medium, large]),
                    goal_positions(S, Q, L, H)), Ranges),
    assertion(Ranges == [zero-0-1, small-3-5, medium-7-9, large-11-12]).

test(degrees_sum_to_one,
     forall(( test_scale(S), scale_quality_names(S, Qs), member(Q, Qs) ))) :-
    set_random(seed(7)),
    random_walk(S, Q, 60, Beliefs),
    forall(member(B, Beliefs),
           ( belief_degrees(S, B, Pairs),
             pairs_values(Pairs, Ds),
             sum_list(Ds, Sum),
             assertion(Sum =:= 1),
             assertion(forall(member(D, Ds), (D >= 0, D =< 1))),
             belief_main(B, Main),
             memberchk(Main-DM, Pairs),
             max_list(Ds, Max),
             assertion(DM =:= Max)
           )).

test(goal_positions_agree_with_goal_holds,
     forall(( test_scale(S), scale_quality_names(S, Qs), member(Q, Qs) ))) :-
    scale_granularity(S, G),
    scale_top_index(S, Top),
    Max is G*Top,
    goal_positions(S, Q, L, H),
    forall(between(0, Max, P),
           (   (goal_holds(S, pb(P, Q), Q) -> In = true ; In = false),
               (P >= L, P =< H -> Exp = true ; Exp = false),
               assertion(In == Exp)
           )).

:- end_tests(qbelief_paper_model).

:- begin_tests(qbelief_scales).

test(paper_granularity, G == 4) :-
    paper_scale(S),
    scale_granularity(S, G).

test(parse_quality, Qs == [small, small, medium, large, zero]) :-
    paper_scale(S),
    maplist(parse_quality(S), ['S', small, 'SMALL', "m", 'L', z], [Q1,Q2,Q3,Q4,Q5,Q6]),
    assertion(Q1 == Q2),
    Qs = [Q2, Q3, Q4, Q5, Q6].

test(unknown_quality, throws(error(qgolog(unknown_quality(huge, _)), _))) :-
    paper_scale(S),
    parse_quality(S, huge, _).

test(count_quality, Qs == [zero, small, small, medium, medium, large, large]) :-
    paper_scale(S),
    maplist(count_quality(S), [0, 1, 4, 5, 8, 9, 12], Qs).

test(width3_file) :-
    scale_from_file('scales/width3.json', S),
    assertion(scale_granularity(S, 3)),
    assertion(scale_top_count(S, 9)).

test(gap, throws(error(qgolog(bad_scale(json, gap(small, 1, 2))), _))) :-
    scale_from_json(_{qualities:[_{name:zero, min:0, max:0},
                                 _{name:small, min:2, max:4}]}, _).

test(duplicate, throws(error(qgolog(bad_scale(json, duplicate_names(_))), _))) :-
    scale_from_json(_{qualities:[_{name:zero, min:0, max:0},
                                 _{name:zero, min:1, max:4}]}, _).

test(unequal, throws(error(qgolog(not_paper_scale(custom, unequal)), _))) :-
    scale_from_json(_{qualities:[_{name:zero, min:0, max:0},
                                 _{name:small, min:1, max:4},
                                 _{name:large, min:5, max:6}]}, S),
    scale_granularity(S, _).

test(no_zero, throws(error(qgolog(not_paper_scale(custom, no_zero)), _))) :-
    scale_from_json(_{qualities:[_{name:low, min:0, max:3},
                                 _{name:high, min:4, max:7}]}, S),
    scale_granularity(S, _).

test(missing_file, throws(error(qgolog(bad_scale('no/such.json', no_file)), _))) :-
    scale_from_file('no/such.json', _).

%   A file that is not UTF-8 gets one clear error, and no encoding
%   warnings before it.
test(not_utf8, [Why-Warnings == not_utf8-[]]) :-
    tmp_file_stream(binary, File, Out),
    format(Out, "{\"name\": \"x", []),
    put_byte(Out, 0xff),
    put_byte(Out, 0xfe),
    format(Out, "\", \"qualities\": []}", []),
    close(Out),
    setup_call_cleanup(
        asserta((user:message_hook(M, warning, _) :- nb_getval(qb_warnings, W0),
                                                       nb_setval(qb_warnings, [M|W0])),
                Ref),
        ( nb_setval(qb_warnings, []),
          catch(scale_from_file(File, _), error(qgolog(bad_scale(_, Why)), _), true),
          nb_getval(qb_warnings, Warnings) ),
        ( erase(Ref), delete_file(File) )).

:- end_tests(qbelief_scales).

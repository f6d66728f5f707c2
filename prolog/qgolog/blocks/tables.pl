:- module(qgolog_blocks_tables,
          [ belief_table/3,             % +Scale, +Count, -Table
            paper_scenario/2,           % ?Table, -Request
            run_table/4,                % +Table, +Scale, +Planner, -RunTable
            paper_tables/2,             % +Planner, -Tables
            result_table/3              % +Caption, +Result, -Table
          ]).

:- set_prolog_flag(optimise, true).     % compiled arithmetic, this file only

/** <module> The paper's tables, recomputed

Each table is a term

    table(Name, Caption, Header, Rows)

with Header a list of cells and Rows a list of row(Label, Cells).  Cells are
numbers, atoms or the atom '' (blank).  Front ends render them as text,
Markdown, LaTeX or JSON.

- belief_table/3 is the paper's Table 1: the degrees of belief in each
  quality for a column first seen with Count blocks, as blocks are taken
  one by one, for every count from the top of the scale down to 0.  Table
  2 is four of them (12, 11, 10 and 9 blocks).
- run_table/4 is one of Tables 3-5: a scenario solved by a planner and run
  in the simulated world.
*/

:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(qgolog/qbelief/scale)).
:- use_module(library(qgolog/qbelief/paper)).
:- use_module(library(qgolog/blocks/solve)).

%!  belief_table(+Scale, +Count:nonneg, -Table) is det.
%
%   Table 1 for a column first seen with Count blocks.  The column of a
%   count c =< Count holds the degrees after Count-c blocks were taken
%   (each take moves the belief one step, 1/G); counts above Count are
%   blank.  Rows: the qualities, top first, as the paper prints them.
%
%   @error qgolog(count_out_of_scale(Count, Max)) above the top.

belief_table(Scale, Count, table(Name, Caption, Header, Rows)) :-
    count_quality(Scale, Count, Seen),
    observed_belief(Scale, Seen, pb(P0, _)),
    scale_top_count(Scale, Max),
    numlist(0, Max, Up),
    reverse(Up, Counts),
    scale_quality_names(Scale, Names0),
    reverse(Names0, Names),
    maplist(degree_row(Scale, Count, P0, Counts), Names, DegreeRows),
    maplist(count_quality(Scale), Counts, CountQualities),
    Rows = [row(qualities, CountQualities), row(blocks, Counts)|DegreeRows],
    format(atom(Name), 'beliefs_~w', [Count]),
    format(atom(Caption), 'Belief fluents table for ~w blocks in the initial state.', [Count]),
    Header = Counts.

degree_row(Scale, Count, P0, Counts, Quality, row(Label, Cells)) :-
    format(atom(Label), '~w(n,s)', [Quality]),
    maplist(degree_cell(Scale, Count, P0, Quality), Counts, Cells).

degree_cell(Scale, Count, P0, Quality, C, Cell) :-
    (   C > Count
    ->  Cell = ''
    ;   P is P0 - (Count - C),
        position_degrees(Scale, P, Pairs),
        memberchk(Quality-D, Pairs),
        (   D =:= 0
        ->  Cell = ''
        ;   Cell = D
        )
    ).

%!  paper_scenario(?Table, -Request) is nondet.
%
%   The scenarios of the paper's Tables 3, 4 and 5.

paper_scenario(table3, _{initial:[7,2,0,11,6], goal:[small,small,medium,medium,small]}).
paper_scenario(table4, _{initial:[12,8,4,9,0], goal:[medium,medium,large,medium,small]}).
paper_scenario(table5, _{initial:[5,3,0,7,10], goal:[large,zero,small,small,large]}).

caption(table3, 'Goal achievement in a well established initial situation.').
caption(table4, 'Goal achievement in a borderline initial situation.').
caption(table5, 'Inability to complete a given goal.').

%!  run_table(+Table, +Scale, +Planner, -RunTable) is det.
%
%   Solve the scenario of Table (table3, table4, table5) and lay the
%   result out as the paper does.  The solve result is the last
%   argument of the table term, `table(Name, Caption, Header, Rows,
%   Result)`, for front ends that show the plan too.

run_table(Name, Scale, Planner,
          table(Name, Caption, Header, Rows, Result)) :-
    paper_scenario(Name, Scenario),
    caption(Name, Caption),
    solve(Scenario.put(_{scale:Scale, planner:Planner}), Result),
    result_rows(Result, Header, Rows).

result_rows(Result, Header, Rows) :-
    length(Result.initial, N),
    numlist(1, N, Header),
    maplist(yes_no, Result.achieved, YesNo),
    Rows = [ row('Initially blocks in col.', Result.initial),
             row('Assigned qualities in initial sit.', Result.observed),
             row('Goal', Result.goal),
             row('Finally blocks in col.', Result.final),
             row('Goal achievement', YesNo)
           ].

yes_no(true, yes).
yes_no(false, no).

%!  result_table(+Caption, +Result, -Table) is det.
%
%   The rows of Tables 3-5 for any solve result (qgolog_blocks_solve:solve/2).

result_table(Caption, Result, table(solve, Caption, Header, Rows, Result)) :-
    result_rows(Result, Header, Rows).

%!  paper_tables(+Planner, -Tables:list) is det.
%
%   Tables 1-5 of the paper, recomputed with the paper's scale; Tables
%   3-5 planned by Planner.  Table 2 is a list of four belief tables.

paper_tables(Planner, [Table1, table2(Table2), T3, T4, T5]) :-
    paper_scale(Scale),
    belief_table(Scale, 11, Table1),
    maplist(belief_table(Scale), [12, 11, 10, 9], Table2),
    run_table(table3, Scale, Planner, T3),
    run_table(table4, Scale, Planner, T4),
    run_table(table5, Scale, Planner, T5).

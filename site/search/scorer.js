/*
 * Search result scoring of the book (html_search_scorer). Sphinx's default weights,
 * plus one rule for ties: Sphinx's index only records whether a page contains a word,
 * so every page that mentions 逆 scores the same, and ties are broken by title, which
 * puts 勘误 (errata) and 前言 (the preface) before the chapters. A reader who types a
 * term wants the chapter that explains it, and in this book a concept is introduced
 * in the first chapter that uses it. So among equal scores, a chapter (book/NN-slug,
 * NN from 01) comes before the preface, the quick start (00) and the errata, and an
 * earlier chapter before a later one.
 * The bonus is below 1, so it never overrides a real difference in score.
 */
var Scorer = {
  score: (result) => {
    const [docname, , , , score] = result;
    const chapter = /^book\/(0[1-9]|[1-9]\d)-/.exec(docname);
    return chapter ? score + (100 - Number(chapter[1])) / 1000 : score;
  },

  // Sphinx's defaults (sphinx/themes/basic/static/searchtools.js, Sphinx 7.4).
  objNameMatch: 11,
  objPartialMatch: 6,
  objPrio: {
    0: 15,
    1: 5,
    2: -5,
  },
  objPrioDefault: 0,
  title: 15,
  partialTitle: 7,
  term: 5,
  partialTerm: 2,
};

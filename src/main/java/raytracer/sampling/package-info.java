/**
 * Sample positions inside a pixel as pure functions of a seed, the pixel and the sample's number:
 * stratified jitter and Owen-scrambled Sobol points. Nothing here keeps state, so the positions a
 * pixel gets do not depend on which thread renders it or in which order.
 */
package raytracer.sampling;
